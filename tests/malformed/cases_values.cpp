// Malformed-file cases (corpus.h): NaN, infinities and out-of-range numbers in every reader, deep
// nesting, and UTF-16 text.
#include "corpus.h"

namespace kp::malformed {

void non_finite(Corpus& c) {
  c.add("nan/inf", "csv all inf rows",
        c.as_motion(c.file("inf.csv", "A_x,A_y,A_z\ninf,inf,inf\ninf,inf,inf\n")), Expect::BadInput,
        "");
  c.add("nan/inf", "csv all nan rows",
        c.as_motion(c.file("nan.csv", "A_x,A_y,A_z\nnan,nan,nan\nnan,nan,nan\n")),
        Expect::BadInput);
  c.add("nan/inf", "csv 1e39 (beyond float)",
        c.as_motion(c.file("e39.csv", "A_x,A_y,A_z\n1e39,0,0\n0,0,0\n")), Expect::BadInput);
  c.add("nan/inf", "bvh nan values",
        c.as_motion(c.file("nan.bvh",
                           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 "
                           "Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\n"
                           "Frame Time: 0.01\nnan 0 0\n0 inf 0\n")),
        Expect::BadInput);
  c.add("nan/inf", "amc nan", c.as_amc(c.file("nan.amc", ":DEGREES\n1\nroot 0 0 0 0 nan 0\n")),
        Expect::BadInput);
  for (const std::string v : {"1e400", "-1e400", "NaN", "Infinity", "1e-400"}) {
    const Expect e = v == "1e-400" ? Expect::Works : Expect::BadInput;
    c.add("nan/inf", "reference " + v,
          c.as_reference(c.file("ref_" + v + ".json", "{\"keyposes\": [" + v + "]}")),
          v == "1e-400" ? Expect::Works : Expect::BadInput);
    c.add("nan/inf", "analysis keyposes " + v,
          c.as_analysis(c.file("analysis_" + v + ".json",
                               "{\"schema\": \"keypose.analysis/1\", \"tempo\": {\"period_s\": "
                               "0.5}, \"keyposes\": [" +
                                   v + "]}")),
          e);
    c.add("nan/inf", "params " + v,
          c.as_params(c.file("params_" + v + ".json", "{\"values\": {\"x\": " + v + "}}")),
          Expect::BadInput);
    c.add("nan/inf", "session offset " + v,
          c.as_session(
              c.file("session_" + v + ".json",
                     "{\"schema\": \"keypose.session/1\", \"inputs\": {\"offset_s\": " + v + "}}")),
          e);
  }
  c.add("nan/inf", "reference csv inf", c.as_reference(c.file("inf_ref.csv", "time\ninf\n")),
        Expect::BadInput);
  c.add("nan/inf", "reference audacity nan", c.as_reference(c.file("nan_ref.txt", "nan\tnan\tx\n")),
        Expect::BadInput);
  c.add("nan/inf", "analysis tempo 1e400",
        c.as_analysis(c.file("tempo_e400.json",
                             "{\"schema\": \"keypose.analysis/1\", \"tempo\": {\"period_s\": "
                             "1e400}, \"keyposes\": []}")),
        Expect::BadInput);
  c.add("nan/inf", "export analysis 1e400", c.as_analysis_export(c.path("analysis_1e400.json")),
        Expect::BadInput);
}

void deep_nesting(Corpus& c) {
  const std::string json = nested("[", "]", 200000);
  const std::string object = nested("{\"a\":", "}", 200000, "1");
  c.add("deep nesting", "params [[[...]]] x200000", c.as_params(c.file("deep_params.json", json)),
        Expect::BadInput);
  c.add("deep nesting", "analysis {a:{a:...}} x200000",
        c.as_analysis(c.file("deep_analysis.json", object)), Expect::BadInput);
  c.add("deep nesting", "reference [[[...]]] x200000",
        c.as_reference(c.file("deep_ref.json", json)), Expect::BadInput);
  c.add("deep nesting", "session view nested x200000",
        c.as_session(c.file("deep_session.json",
                            "{\"schema\": \"keypose.session/1\", \"view\": " + object + "}")),
        Expect::BadInput);
  c.add("deep nesting", "session [[[...]]] x200000", c.as_session(c.file("deep_s2.json", json)),
        Expect::BadInput);
  c.add("deep nesting", "eaf <a><a>... x200000",
        c.as_reference(c.file("deep.eaf", nested("<a>", "</a>", 200000))), Expect::BadInput);
  std::string bvh =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition "
      "Zposition\n";
  for (int i = 0; i < 100000; ++i) bvh += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 100000; ++i) bvh += "}\n";
  bvh += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  c.add("deep nesting", "bvh 100000 nested joints", c.as_motion(c.file("deep.bvh", bvh)),
        Expect::BadInput);
}

void utf16(Corpus& c) {
  c.add("UTF-16", "session UTF-16",
        c.as_session(c.file("u16_session.json", utf16le(Corpus::kGoodSession))), Expect::BadInput);
  c.add("UTF-16", "analysis UTF-16",
        c.as_analysis(c.file("u16_analysis.json", utf16le(Corpus::kGoodAnalysis))),
        Expect::BadInput);
  c.add("UTF-16", "params UTF-16", c.as_params(c.file("u16_params.json", utf16le("{}"))),
        Expect::BadInput);
  c.add("UTF-16", "reference json UTF-16",
        c.as_reference(c.file("u16_ref.json", utf16le("{\"keyposes\": [1]}"))), Expect::BadInput);
  c.add("UTF-16", "reference csv UTF-16",
        c.as_reference(c.file("u16_ref.csv", utf16le("time\n1.0\n"))), Expect::BadInput);
  c.add("UTF-16", "reference eaf UTF-16",
        c.as_reference(c.file("u16.eaf", utf16le("<ANNOTATION_DOCUMENT/>"))), Expect::BadInput);
  c.add("UTF-16", "csv UTF-16", c.as_motion(c.file("u16.csv", utf16le("A_x,A_y,A_z\n1,2,3\n"))),
        Expect::BadInput);
  c.add("UTF-16", "bvh UTF-16", c.as_motion(c.file("u16.bvh", utf16le("HIERARCHY\nROOT Hips\n"))),
        Expect::BadInput);
  c.add("UTF-16", "asf UTF-16", c.as_skeleton(c.file("u16.asf", utf16le(":version 1.10\n"))),
        Expect::BadInput);
}

}  // namespace kp::malformed
