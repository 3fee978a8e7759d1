#pragma once
// Importing a reference annotation (a master's manual key poses) and scoring the document
// against it. ELAN .eaf and Keypose session files are read here; JSON (analysis files, the
// reference format), CSV/TSV and Audacity labels by core/eval's read_key_pose_reference. The
// studio (import_reference) and `keypose evaluate` (read_reference_key_poses) both read through
// read_any_reference below, so they take the same formats the same way. An interval (Audacity,
// ELAN) stands for the key pose at its start, as in core/eval; rejected key poses are no truth.
#include <string>

#include "annotation/annotation_document.h"
#include "eval/key_pose_matching.h"
#include "eval/key_pose_reference.h"

namespace kp {

// By extension and content: .eaf -> ELAN; a JSON file whose schema is "keypose.session/N" -> the
// session's active (not rejected) key poses, their notes as labels; anything else -> core/eval.
// Throws FileError naming file, position and reason.
ReferenceAnnotation import_reference(const std::string& path);

// The same files read for scoring: the times, the format and the beat period when the file
// states one (a JSON "tempo", a session's detected beat period). Throws FileError as above.
KeyPoseReference read_reference_key_poses(const std::string& path);

// ELAN: every ALIGNABLE_ANNOTATION of `tier` (none given: of the "keyposes" tier when the file
// has one, as this program writes them, else of every tier), at the time of
// its first time slot (TIME_ORDER's TIME_VALUE, milliseconds). Unaligned slots are skipped, and so
// are annotations whose value marks a rejected key pose (is_rejected_label, core/eval).
ReferenceAnnotation read_elan_reference(const std::string& path, const std::string& tier = {});

// The document's active key poses against its reference (empty score without one).
// tolerance_s <= 0: core/eval's default from the beat period (0.1 s when there is none).
KeyPoseScore score_against_reference(const AnnotationDocument& document, double tolerance_s = 0.0);

}  // namespace kp
