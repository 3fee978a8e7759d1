#pragma once
// Older session files brought up to the current schema (core/annotation/session_file.h), one
// step per version, so that a session written by any earlier Keypose Studio still opens and
// nothing the master decided in it is lost. A later field is added by bumping
// kSessionSchemaVersion and adding one step to session_migration.cpp, never by reading keys
// that may or may not be there.
#include <nlohmann/json.hpp>

namespace kp {

// `j` is a parsed session of schema version `from_version` (>= 1, < current). Returns it as the
// current schema would have written it. Throws std::invalid_argument naming a malformed field.
nlohmann::json migrate_session_json(nlohmann::json j, int from_version);

}  // namespace kp
