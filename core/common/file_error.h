#pragma once
// The one exception type for every file boundary (docs/architecture.md): it names the file, where
// in it the problem is, and what is wrong, so that one line on stderr or one message box says it.
#include <stdexcept>
#include <string>

namespace kp {

class FileError : public std::runtime_error {
public:
  FileError(std::string file, std::string position, std::string reason)
      : std::runtime_error(compose(file, position, reason)),
        file_(std::move(file)),
        position_(std::move(position)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& position() const { return position_; }
  const std::string& reason() const { return reason_; }

private:
  static std::string compose(const std::string& file, const std::string& position,
                             const std::string& reason) {
    std::string text = file;
    if (!position.empty()) text += " (" + position + ")";
    text += ": " + reason;
    return text;
  }
  std::string file_;
  std::string position_;
  std::string reason_;
};

}  // namespace kp
