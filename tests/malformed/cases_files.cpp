// Malformed-file cases (corpus.h): files cut at many lengths, empty files, files under the wrong
// extension, and headers declaring absurd counts.
#include "corpus.h"

namespace kp::malformed {

void truncations(Corpus& c) {
  struct Source {
    std::string file, ext;
    int cuts;
    std::function<std::vector<std::string>(const std::string&)> use;
  };
  const std::vector<Source> sources = {
      {shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"), ".c3d", 14,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample01_format_variants/Eb015vr.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample01_format_variants/Eb015si.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d"), ".c3d", 8,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh"), ".bvh", 10,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("markers_csv/dance1_markers_mm.csv"), ".csv", 10,
       [&](const std::string& p) { return c.as_motion(p); }},
      {shared("asf_amc/cmu_dance/143.asf"), ".asf", 8,
       [&](const std::string& p) { return c.as_skeleton(p); }},
      {shared("asf_amc/cmu_dance/143_35.amc"), ".amc", 8,
       [&](const std::string& p) { return c.as_amc(p); }},
      {shared("beat_audio/madmom_sample/sample.wav"), ".wav", 6,
       [&](const std::string& p) { return c.as_audio(p); }},
      {c.good_analysis_, ".json", 6, [&](const std::string& p) { return c.as_analysis(p); }},
      {c.good_session_, ".json", 6, [&](const std::string& p) { return c.as_session(p); }},
  };
  for (const Source& s : sources) {
    const std::string bytes = read_bytes(s.file);
    const std::string stem = fs::path(s.file).stem().string();
    // Cuts inside the first kilobyte (headers) and spread over the whole file.
    std::vector<std::size_t> lengths = {1, 7, 100, 511};
    for (int k = 1; k <= s.cuts; ++k)
      lengths.push_back(bytes.size() * std::size_t(k) / (s.cuts + 1));
    for (const std::size_t n : lengths) {
      if (n >= bytes.size()) continue;
      const std::string name = "cut_" + stem + "_" + std::to_string(n) + s.ext;
      const std::string p = c.file(name, bytes.substr(0, n));
      // A JSON cut anywhere is not JSON; a cut header is unreadable (C3D's is 512 bytes, WAV's
      // 44); a cut data section may leave a shorter valid recording.
      const bool must_fail =
          s.ext == ".json" || (s.ext == ".c3d" && n <= 511) || (s.ext == ".wav" && n <= 7);
      c.add("truncated", name, s.use(p), must_fail ? Expect::BadInput : Expect::WorksOrBadInput);
    }
  }
}

void empty_files(Corpus& c) {
  for (const std::string ext : {".c3d", ".bvh", ".csv", ".tsv", ".txt"})
    c.add("zero length", "empty" + ext, c.as_motion(c.file("empty" + ext, "")), Expect::BadInput);
  c.add("zero length", "empty.amc", c.as_amc(c.file("empty.amc", "")), Expect::BadInput);
  c.add("zero length", "empty.asf", c.as_skeleton(c.file("empty.asf", "")), Expect::BadInput);
  c.add("zero length", "empty.wav", c.as_audio(c.file("empty.wav", "")), Expect::BadInput);
  c.add("zero length", "empty params", c.as_params(c.file("empty.params.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty analysis", c.as_analysis(c.file("empty.analysis.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty session", c.as_session(c.file("empty.session.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty reference.json", c.as_reference(c.file("empty.ref.json", "")),
        Expect::BadInput);
  c.add("zero length", "empty reference.csv", c.as_reference(c.file("empty.ref.csv", "")),
        Expect::WorksOrBadInput);
  c.add("zero length", "empty analysis (export)",
        c.as_analysis_export(c.path("empty.analysis.json")), Expect::BadInput);
}

void wrong_extensions(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::string bvh = read_bytes(shared("bvh/cmu_salsa_pair_60_61_trial12/60_12_scaled.bvh"));
  const std::string wav = read_bytes(shared("beat_audio/madmom_sample/sample.wav"));
  c.add("wrong extension", "c3d named .bvh", c.as_motion(c.file("c3d_as.bvh", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d named .csv", c.as_motion(c.file("c3d_as.csv", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "bvh named .c3d", c.as_motion(c.file("bvh_as.c3d", bvh)),
        Expect::BadInput);
  c.add("wrong extension", "wav named .c3d", c.as_motion(c.file("wav_as.c3d", wav)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as music", c.as_audio(c.file("c3d_as.wav", c3d)), Expect::BadInput);
  c.add("wrong extension", "unknown motion extension", c.as_motion(c.file("motion.xyz", bvh)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as params", c.as_params(c.file("c3d_as_params.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as analysis", c.as_analysis(c.file("c3d_as_analysis.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "c3d as session", c.as_session(c.file("c3d_as_session.json", c3d)),
        Expect::BadInput);
  c.add("wrong extension", "wav as reference .txt", c.as_reference(c.file("wav_as_ref.txt", wav)),
        Expect::BadInput);
  c.add("wrong extension", "reference .xml", c.as_reference(c.file("ref.xml", "<a/>")),
        Expect::BadInput);
  c.add("wrong extension", "session as reference .csv",
        c.as_reference(c.file("session_as_ref.csv", Corpus::kGoodSession)), Expect::BadInput);
  c.add("wrong extension", "analysis as session", c.as_session(c.good_analysis_), Expect::BadInput);
  c.add("wrong extension", "session as analysis", c.as_analysis(c.good_session_), Expect::BadInput);
  c.add("wrong extension", "bvh as skeleton", c.as_skeleton(c.file("bvh_as.asf", bvh)),
        Expect::BadInput);
}

void huge_counts(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  auto header = [&](const std::string& name, const std::function<void(std::string&)>& edit,
                    Expect expect = Expect::BadInput) {
    std::string b = c3d;
    edit(b);
    c.add("huge counts", name, c.as_motion(c.file(name + ".c3d", b)), expect);
  };
  header(
      "c3d_points_65535", [](std::string& b) { put16(b, 2, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_last_frame_65535", [](std::string& b) { put16(b, 8, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_first_after_last", [](std::string& b) { put16(b, 6, 60000); }, Expect::WorksOrBadInput);
  header(
      "c3d_analog_65535", [](std::string& b) { put16(b, 4, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_data_block_65535", [](std::string& b) { put16(b, 16, 65535); }, Expect::WorksOrBadInput);
  header(
      "c3d_parameter_block_0", [](std::string& b) { b[0] = 0; }, Expect::BadInput);
  header(
      "c3d_parameter_block_255", [](std::string& b) { b[0] = char(255); }, Expect::BadInput);
  header(
      "c3d_rate_nan", [](std::string& b) { put_float(b, 20, NAN); }, Expect::WorksOrBadInput);
  header(
      "c3d_rate_huge", [](std::string& b) { put_float(b, 20, 3e38f); }, Expect::WorksOrBadInput);
  header(
      "c3d_scale_inf", [](std::string& b) { put_float(b, 12, INFINITY); }, Expect::WorksOrBadInput);
  header(
      "c3d_parameters_0xff",
      [](std::string& b) {
        for (std::size_t i = 516; i < std::min<std::size_t>(b.size(), 512 * 6); ++i)
          b[i] = char(0xFF);
      },
      Expect::WorksOrBadInput);
  std::mt19937 random(19);
  for (int k = 0; k < 6; ++k)
    header(
        "c3d_parameters_noise_" + std::to_string(k),
        [&](std::string& b) {
          for (int n = 0; n < 40; ++n) b[512 + random() % 1536] = char(random());
        },
        Expect::WorksOrBadInput);

  c.add("huge counts", "bvh frames 999999999",
        c.as_motion(c.file("frames.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 "
                           "Xposition Yposition Zposition Zrotation Xrotation "
                           "Yrotation\n End Site\n {\n OFFSET 0 1 0\n }\n}\n"
                           "MOTION\nFrames: 999999999\nFrame Time: 0.01\n"
                           "0 0 0 0 0 0\n")),
        Expect::BadInput);
  c.add("huge counts", "bvh channels 100000000",
        c.as_motion(c.file("channels.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS "
                           "100000000 Xposition\n}\nMOTION\nFrames: 1\n"
                           "Frame Time: 0.01\n0\n")),
        Expect::BadInput);
  c.add("huge counts", "bvh frame time 1e-300",
        c.as_motion(c.file("frametime.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                           "Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\n"
                           "Frame Time: 1e-300\n0 0 0\n1 1 1\n")),
        Expect::BadInput);
  // Three frames 10^6 s apart: 833 hours at 10^-6 Hz, whose beat grid at a typed tempo once took
  // all the memory there was (tests/fuzz/regression/motion_analysis/oom-*).
  std::vector<std::string> slow = c.as_motion(c.file(
      "rate_1e-6.csv", "frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,1000000,1,2,3\n2,2000000,1,2,3\n"));
  slow.insert(slow.end(), {"--tempo", "60"});
  c.add("huge counts", "csv at 1e-6 Hz with a tempo", slow, Expect::BadInput,
        "is the frame rate right?");
  c.add("huge counts", "amc frame 2147483647",
        c.as_amc(c.file("bigframe.amc", ":DEGREES\n2147483647\nroot 0 0 0 0 0 0\n")),
        Expect::BadInput);
  std::string wav = read_bytes(shared("beat_audio/madmom_sample/sample.wav"));
  std::string w = wav;
  std::memcpy(&w[4], "\xFF\xFF\xFF\xFF", 4);
  c.add("huge counts", "wav riff size 4 GB", c.as_audio(c.file("riff4g.wav", w)),
        Expect::WorksOrBadInput);
  w = wav;
  const std::size_t data = w.find("data");
  if (data != std::string::npos) std::memcpy(&w[data + 4], "\xF0\xFF\xFF\x7F", 4);
  c.add("huge counts", "wav data size 2 GB", c.as_audio(c.file("data2g.wav", w)),
        Expect::WorksOrBadInput);
  w = wav;
  std::memcpy(&w[22], "\xFF\x7F", 2);  // channels
  c.add("huge counts", "wav 32767 channels", c.as_audio(c.file("channels.wav", w)),
        Expect::BadInput);
  w = wav;
  std::memcpy(&w[24], "\x01\x00\x00\x00", 4);  // 1 Hz
  c.add("huge counts", "wav 1 Hz", c.as_audio(c.file("rate1.wav", w)), Expect::WorksOrBadInput);
  std::string wide = "A_x,A_y,A_z";
  for (int i = 0; i < 200000; ++i) wide += ",P" + std::to_string(i) + "_x";
  c.add("huge counts", "csv 200000 columns", c.as_motion(c.file("wide.csv", wide + "\n1,2,3\n")),
        Expect::BadInput);
  c.add("huge counts", "csv 10 MB line",
        c.as_motion(c.file("longline.csv", "A_x,A_y,A_z\n" + std::string(10 << 20, '1') + "\n")),
        Expect::BadInput);
}

}  // namespace kp::malformed
