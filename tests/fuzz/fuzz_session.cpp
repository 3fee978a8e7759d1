// The session reader on any text, and the round trip every session read must survive: what was
// read can be written (no exception: a session that cannot be saved loses the user's work), and
// what was written reads back to the same text.
#include "annotation/session_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(kp::fuzz::as_text(data, size));
  const std::string path = (kp::fuzz::scratch_dir() / "fuzz.session.json").string();
  return kp::fuzz::expect_file_error_only([&] {
    const kp::Session session = kp::session_from_text(text, path);
    const std::string written = kp::session_to_text(session, path);
    const kp::Session again = kp::session_from_text(written, path);
    kp::fuzz::require(kp::session_to_text(again, path) == written,
                      "a written session reads back to the same text");
  });
}
