#pragma once
// Exporting the reviewed key poses in the formats other tools read (docs/export-formats.md
// documents every column and field): CSV (with a JSON sidecar for the provenance) and JSON (with
// the parameters), Audacity labels, ELAN .eaf. Numbers always use '.' as the decimal point whatever
// the locale; the output depends only on its inputs (no export date), so golden files can check it
// byte for byte.
//
// Every key pose is exported with its status, rejected ones included (a status column in CSV and
// JSON, the status in the Audacity label and the ELAN annotation value), so the file keeps the
// whole review; ExportOptions::include_rejected = false leaves them out. Readers that want the
// master's key poses skip "rejected", as core/eval's reference readers do.
#include <string>
#include <vector>

#include "annotation/annotation_document.h"

namespace kp {

// What the document alone does not know: where the media are and how the clocks relate.
struct ExportSource {
  std::string music_path;  // absolute or "" (ELAN links it as its media)
  std::string motion_path;
  double offset_s = 0.0;   // audio time = offset + motion time * (1 + drift_ppm / 1e6)
  double drift_ppm = 0.0;  // written (JSON, the CSV's sidecar) only when not 0
};

// What to write, where the formats allow a choice.
struct ExportOptions {
  bool include_rejected = true;  // false: only the active key poses
};

// The key poses an export writes, in time order.
std::vector<KeyPose> exported_key_poses(const AnnotationDocument& document,
                                        const ExportOptions& options);

// CSV that spreadsheet and data-frame readers take with no options (pandas.read_csv, R's
// read.csv): one header line, one row per key pose, no comment lines, the unit in the name of
// every quantity (time_s). What the table does not say (provenance, frame rate, inputs) goes in
// a sidecar JSON beside it, csv_sidecar_path(): "keyposes.csv" -> "keyposes.csv.json".
std::string key_poses_csv(const AnnotationDocument& document, const ExportOptions& options = {});
std::string key_poses_csv_sidecar(const AnnotationDocument& document, const ExportSource& source,
                                  const std::string& csv_file_name,
                                  const ExportOptions& options = {});
std::string csv_sidecar_path(const std::string& csv_path);
std::string key_poses_json(const AnnotationDocument& document, const ExportSource& source,
                           const ExportOptions& options = {});
std::string audacity_labels(const AnnotationDocument& document, const ExportOptions& options = {});
// The key poses as intervals [t, t + 40 ms] (ELAN has no points; shortened so that neighbours
// never overlap) on tier "keyposes", the beats on tier "beats". Times are the motion clock; the
// music's TIME_ORIGIN carries the offset, so ELAN plays the music in step. The music is linked by
// its absolute file:/// URL and, when eaf_path (where the .eaf goes) is given, by
// RELATIVE_MEDIA_URL too, which ELAN uses when the folder has moved. A relative music path is
// taken from the current folder.
std::string elan_eaf(const AnnotationDocument& document, const ExportSource& source,
                     const ExportOptions& options = {}, const std::string& eaf_path = {});

// Each writes its text atomically; FileError on failure. The CSV writer writes its sidecar too
// (first, so that a CSV never stands without one).
void write_key_poses_csv(const std::string& path, const AnnotationDocument& document,
                         const ExportSource& source, const ExportOptions& options = {});
void write_key_poses_json(const std::string& path, const AnnotationDocument& document,
                          const ExportSource& source, const ExportOptions& options = {});
void write_audacity_labels(const std::string& path, const AnnotationDocument& document,
                           const ExportOptions& options = {});
void write_elan_eaf(const std::string& path, const AnnotationDocument& document,
                    const ExportSource& source, const ExportOptions& options = {});

// '.'-decimal fixed notation with `decimals` digits, independent of the C and C++ locales.
std::string format_decimal(double value, int decimals);

}  // namespace kp
