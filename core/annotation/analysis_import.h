#pragma once
// A `keypose analyze` output file (schema keypose.analysis/1, docs/export-formats.md) as a session,
// so that `keypose export --analysis A.json` exports a detection nobody has reviewed yet. Every key
// pose is "detected"; the provenance date is the file's modification time (the analysis file does
// not record when it ran).
#include <string>

#include "annotation/session_file.h"

namespace kp {

// Relative input paths (as given to `keypose analyze`) become absolute: from the current folder
// when the file is there, else from the analysis file's folder. Throws FileError naming the file,
// the member and the reason.
Session session_from_analysis_file(const std::string& path);

}  // namespace kp
