// The analysis stages fed arbitrary motion (no file in between): any number of frames (none,
// one, a few thousand), extreme frame rates, constant, NaN, infinite and huge coordinates, whole
// markers missing. The body model may refuse the marker set and a stage may refuse its input
// with an exception (the command line and the application report it); memory errors, undefined
// behaviour, hangs and non-finite key pose times are bugs.
//
// Input layout: [names][rate][mode][method][values...]: names picks a marker set (the
// synthetic dancer's 21 joints or 39 Plug-in Gait markers, or a prefix of them); rate picks from
// kRates; mode says how the values become coordinates (raw floats, small steps, a constant).
#include <cmath>
#include <cstring>
#include <memory>

#include "analysis/pipeline.h"
#include "fuzz_input.h"
#include "synth/skeleton_rig.h"

namespace {

constexpr double kRates[] = {120.0, 60.0, 30.0, 1.0, 0.5, 1000.0, 1e5,   1e-3,
                             200.0, 24.0, 7.3,  1e7, 2.0, 100.0,  59.94, 1e-6};
constexpr int kMaxFrames = 3000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const uint8_t names = data[0], rate = data[1], mode = data[2], method = data[3];
  data += 4;
  size -= 4;
  auto clip = std::make_shared<kp::MotionClip>();
  const bool markers = names & 1;
  const auto& rig = kp::synth::SkeletonRig::joint_names();
  const auto& pig = kp::synth::SkeletonRig::marker_names();
  const std::size_t available = markers ? pig.size() : rig.size();
  const std::size_t count = (names & 2) ? 1 + (names >> 2) % available : available;
  for (std::size_t i = 0; i < count; ++i) clip->point_names.push_back(markers ? pig[i] : rig[i]);
  clip->frame_rate = kRates[rate % std::size(kRates)];
  clip->start_time_s = (mode & 0x80) ? -3.5 : 0.0;
  const std::size_t values_per_frame = count * 3;
  std::size_t frames = 0;
  switch (mode & 3) {
    case 0:  // raw floats: NaN, inf, denormals, 1e38
      frames = size / (values_per_frame * 4);
      break;
    case 1:  // one signed byte per value, as steps of a walk (smooth-ish motion)
    case 2:  // constant: every frame the first one's values
      frames = size / values_per_frame;
      break;
    default:  // few bytes, many frames: the bytes repeated (long recordings of a short loop)
      frames = size == 0 ? 0 : std::size_t(1 + (mode >> 2) % 32) * 100;
      break;
  }
  frames = std::min<std::size_t>(frames, kMaxFrames);
  clip->frame_count = int(frames);
  clip->xyz.resize(frames * values_per_frame);
  for (std::size_t i = 0; i < clip->xyz.size(); ++i) {
    float v = 0.0f;
    if ((mode & 3) == 0) {
      std::memcpy(&v, data + i * 4, 4);
    } else if ((mode & 3) == 1) {
      const float step = float(int8_t(data[i])) * 0.001f;
      v = (i >= values_per_frame ? clip->xyz[i - values_per_frame] : float(i % 7)) + step;
    } else if ((mode & 3) == 2) {
      v = float(int8_t(data[i % values_per_frame])) * 0.01f;
    } else {
      v = float(int8_t(data[i % size])) * 0.01f + float(i / values_per_frame) * 1e-4f;
    }
    clip->xyz[i] = v;
  }
  kp::AnalysisInputs inputs;
  inputs.method = (method & 1) ? kp::Method::Motion : kp::Method::Music;
  if (method & 2) inputs.tempo_bpm = 10.0 + double(method >> 2) * 6.0;
  if ((method & 6) == 6) inputs.first_beat_s = double(method >> 4) - 4.0;
  if (method & 8) inputs.downbeat_s = double(method >> 4) * 0.7 - 2.0;  // a marked bar
  try {
    inputs.body = std::make_shared<kp::BodyModel>(kp::BodyModel::detect(*clip));
  } catch (const kp::BodyModelError&) {
    return 0;  // the marker set is not a body: the command line says so
  }
  inputs.motion = clip;
  try {
    const kp::AnalysisResult result = kp::analyze(inputs, kp::Parameters());
    for (const auto& k : result.keyposes)
      kp::fuzz::require(std::isfinite(k.time_s), "key pose times are finite");
    for (const double t : result.beats.times_s)
      kp::fuzz::require(std::isfinite(t), "beat times are finite");
  } catch (const std::exception&) {
    // a stage refused the input with a message: reported, not a crash
  }
  return 0;
}
