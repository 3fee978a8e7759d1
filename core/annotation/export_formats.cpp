#include "annotation/export_formats.h"

#include "annotation/key_pose_sheet.h"
#include "annotation/motion_export.h"
#include "common/file_error.h"

namespace kp {
namespace {

using Written = std::vector<std::string>;

Written csv(const std::string& path, const ExportInputs& in) {
  write_key_poses_csv(path, *in.document, in.source, in.options);
  return {csv_sidecar_path(path), path};
}
Written json(const std::string& path, const ExportInputs& in) {
  write_key_poses_json(path, *in.document, in.source, in.options);
  return {path};
}
Written audacity(const std::string& path, const ExportInputs& in) {
  write_audacity_labels(path, *in.document, in.options);
  return {path};
}
Written eaf(const std::string& path, const ExportInputs& in) {
  write_elan_eaf(path, *in.document, in.source, in.options);
  return {path};
}
Written c3d_events(const std::string& path, const ExportInputs& in) {
  write_c3d_with_key_poses(path, *in.clip, *in.document);
  return {path};
}
Written clips(const std::string& path, const ExportInputs& in) {
  return write_primitive_clips(path, in.source.motion_path, *in.clip, *in.document);
}
Written sheet(const std::string& path, const ExportInputs& in) {
  SheetOptions options;
  options.title = in.title;
  options.language = in.language;
  options.clip = in.clip;
  write_key_pose_sheet(path, *in.document, in.source, options);
  return {path};
}

constexpr ExportFormat kFormats[] = {
    {"csv", "csv", false, false, false, "the key poses with their status as a CSV table", csv},
    {"json", "json", false, false, false, "the whole review and the parameters as JSON", json},
    {"audacity", "txt", false, false, false,
     "the key poses with their status as an Audacity label track", audacity},
    {"eaf", "eaf", false, false, false, "key poses and beats as ELAN tiers linked to the music",
     eaf},
    {"c3d-events", "c3d", false, true, true, "the capture as C3D with one event per key pose",
     c3d_events},
    {"clips", "", true, true, true, "a folder with one BVH or C3D per motion primitive", clips},
    {"pdf", "pdf", false, false, true, "the printable key pose sheet with stick figures", sheet},
};

}  // namespace

std::span<const ExportFormat> export_formats() {
  return kFormats;
}

const ExportFormat* find_export_format(std::string_view key) {
  for (const ExportFormat& f : kFormats)
    if (key == f.key) return &f;
  return nullptr;
}

std::string export_format_keys(const char* separator) {
  std::string keys;
  for (const ExportFormat& f : kFormats) {
    if (!keys.empty()) keys += separator;
    keys += f.key;
  }
  return keys;
}

std::vector<std::string> write_export(const ExportFormat& format, const std::string& path,
                                      const ExportInputs& inputs) {
  if (format.needs_motion && !inputs.clip)
    throw FileError(path, "", "this export needs the motion capture, and there is none");
  return format.write(path, inputs);
}

}  // namespace kp
