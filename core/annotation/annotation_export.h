#pragma once
// Exporting the reviewed key poses in the formats other tools read (docs/export-formats.md
// documents every column and field): CSV and JSON (with the parameters), Audacity labels, ELAN
// .eaf. Numbers always use '.' as the decimal point whatever the locale; the output depends
// only on its inputs (no export date), so golden files can check it byte for byte.
//
// Exported key poses are the active ones (rejected are left out), except in JSON, which keeps the
// whole review (status "rejected" included; readers skip them, as core/eval does).
#include <string>

#include "annotation/annotation_document.h"

namespace kp {

// What the document alone does not know: where the media are and how the clocks relate.
struct ExportSource {
  std::string music_path;  // absolute or "" (ELAN links it as its media)
  std::string motion_path;
  double offset_s = 0.0;  // audio time = motion time + offset
};

std::string key_poses_csv(const AnnotationDocument& document);
std::string key_poses_json(const AnnotationDocument& document, const ExportSource& source);
std::string audacity_labels(const AnnotationDocument& document);
// The key poses as intervals [t, t + 40 ms] (ELAN has no points; shortened so that neighbours
// never overlap) on tier "keyposes", the beats on tier "beats". Times are the motion clock; the
// music's TIME_ORIGIN carries the offset, so ELAN plays the music in step.
std::string elan_eaf(const AnnotationDocument& document, const ExportSource& source);

// Each writes its text atomically; FileError on failure.
void write_key_poses_csv(const std::string& path, const AnnotationDocument& document);
void write_key_poses_json(const std::string& path, const AnnotationDocument& document,
                          const ExportSource& source);
void write_audacity_labels(const std::string& path, const AnnotationDocument& document);
void write_elan_eaf(const std::string& path, const AnnotationDocument& document,
                    const ExportSource& source);

// '.'-decimal fixed notation with `decimals` digits, independent of the C and C++ locales.
std::string format_decimal(double value, int decimals);

}  // namespace kp
