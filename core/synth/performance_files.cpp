// Writing a synthetic performance to disk: music.wav, motion.c3d / motion.bvh, truth.json.
#include <filesystem>
#include <system_error>

#include "audio/audio_file.h"
#include "common/atomic_file.h"
#include "common/file_error.h"
#include "motion/bvh_document.h"
#include "motion/c3d_writer.h"
#include "synth/performance_synth.h"
#include "synth/stereo_wav.h"
#include "synth/truth_file.h"

namespace kp::synth {

WrittenFiles write_performance(const Performance& p, const std::string& directory,
                               MotionFormat format) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory))
    throw FileError(directory, "",
                    "cannot create the output folder: " +
                        (error ? error.message() : std::string("not a folder")));
  WrittenFiles files;
  files.directory = directory;
  const auto in_dir = [&](const char* name) { return (fs::path(directory) / name).string(); };
  files.music = in_dir("music.wav");
  if (p.music_stereo.empty())
    write_wav(files.music, p.music);
  else
    write_stereo_wav(files.music, p.music_stereo, p.music.sample_rate);
  if (format != MotionFormat::Bvh) {
    files.c3d = in_dir("motion.c3d");
    write_c3d(files.c3d, p.markers);
  }
  if (format != MotionFormat::C3d) {
    files.bvh = in_dir("motion.bvh");
    write_bvh_document(files.bvh, p.bvh);
  }
  files.truth = in_dir("truth.json");
  write_text_atomically(files.truth, truth_to_json(p, files).dump(2) + "\n");
  return files;
}

}  // namespace kp::synth
