#pragma once
// The one table of key pose export formats: `keypose export --format KEY`, the File > Export
// menu (which adds its own pictures of the timeline beside these) and docs/export-formats.md
// (a test checks that it documents every key) all read it. A new format is one row here.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "annotation/annotation_document.h"
#include "annotation/annotation_export.h"
#include "motion/motion_clip.h"

namespace kp {

// Everything a writer may use.
struct ExportInputs {
  const AnnotationDocument* document = nullptr;
  ExportSource source;
  const MotionClip* clip = nullptr;  // the capture: required by some formats, used by others
  std::string title;                 // of the key pose sheet; "" = "Key poses"
  std::string language = "en";       // of the key pose sheet: "en" or "ja"
  ExportOptions options;             // rejected key poses in the key pose lists, or not
};

struct ExportFormat {
  const char* key;          // "csv": the --format value
  const char* suffix;       // the file's extension without the dot; "" when it writes a folder
  bool writes_folder;       // the path is a folder (created when missing)
  bool needs_motion;        // refused without the capture
  bool uses_motion;         // reads the capture when there is one (frames, stick figures)
  const char* description;  // one line for --help and the docs
  // Writes `path`; returns the files written (one, or each file of a folder).
  std::vector<std::string> (*write)(const std::string& path, const ExportInputs& inputs);
};

std::span<const ExportFormat> export_formats();
// The row with this key, or null.
const ExportFormat* find_export_format(std::string_view key);
// "csv|json|..." for usage lines.
std::string export_format_keys(const char* separator = "|");

// Checks the inputs against the row (FileError naming `path` when the format needs the motion
// and there is none) and writes. FileError on any failure; nothing half-written replaces a file.
std::vector<std::string> write_export(const ExportFormat& format, const std::string& path,
                                      const ExportInputs& inputs);

}  // namespace kp
