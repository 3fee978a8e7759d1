#pragma once
// Reading fields of a parsed JSON file with messages that say where the problem is
// ("key_poses[3].time_s: expected a number"). Used by the session, annotation and reference
// readers; each throws std::invalid_argument, which the file-level reader turns into a FileError.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "common/file_error.h"

namespace kp::json_fields {

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline std::string item(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": " + what);
}

inline const nlohmann::json& require_object(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) fail(path.empty() ? "top level" : path, "expected an object");
  return j;
}

inline const nlohmann::json* find(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

inline double number(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "not a finite number");
  return v;
}

inline double require_number(const nlohmann::json& j, const std::string& key,
                             const std::string& path) {
  const nlohmann::json* v = find(j, key);
  if (!v) fail(join(path, key), "missing");
  return number(*v, join(path, key));
}

inline double optional_number(const nlohmann::json& j, const std::string& key,
                              const std::string& path, double fallback) {
  const nlohmann::json* v = find(j, key);
  return v ? number(*v, join(path, key)) : fallback;
}

// A number that may be absent (or null): nullopt then.
inline std::optional<double> maybe_number(const nlohmann::json& j, const std::string& key,
                                          const std::string& path) {
  const nlohmann::json* v = find(j, key);
  if (!v) return std::nullopt;
  return number(*v, join(path, key));
}

inline int optional_int(const nlohmann::json& j, const std::string& key, const std::string& path,
                        int fallback) {
  const nlohmann::json* v = find(j, key);
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(join(path, key), "expected an integer");
  const auto n = v->get<long long>();
  if (n < 0 || n > 1000000000) fail(join(path, key), "out of range");
  return int(n);
}

inline std::string optional_string(const nlohmann::json& j, const std::string& key,
                                   const std::string& path, const std::string& fallback = {}) {
  const nlohmann::json* v = find(j, key);
  if (!v) return fallback;
  if (!v->is_string()) fail(join(path, key), "expected a string");
  return v->get<std::string>();
}

inline bool optional_bool(const nlohmann::json& j, const std::string& key, const std::string& path,
                          bool fallback) {
  const nlohmann::json* v = find(j, key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(join(path, key), "expected true or false");
  return v->get<bool>();
}

// An array field, or an empty array when absent.
inline const nlohmann::json& optional_array(const nlohmann::json& j, const std::string& key,
                                            const std::string& path) {
  static const nlohmann::json empty = nlohmann::json::array();
  const nlohmann::json* v = find(j, key);
  if (!v) return empty;
  if (!v->is_array()) fail(join(path, key), "expected an array");
  return *v;
}

// "key_poses[3].time_s: missing" read from `file` -> FileError(file, "key_poses[3].time_s",
// "missing").
inline FileError file_error(const std::string& file, const std::invalid_argument& e) {
  const std::string what = e.what();
  const std::size_t colon = what.find(": ");
  if (colon == std::string::npos) return FileError(file, "", what);
  return FileError(file, what.substr(0, colon), what.substr(colon + 2));
}

}  // namespace kp::json_fields
