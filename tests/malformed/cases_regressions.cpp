// Malformed-file cases (corpus.h): the exact inputs of the crashes found before, random bytes and
// zeros, and the whole corpus in order.
#include "corpus.h"

namespace kp::malformed {

void issue_cases(Corpus& c) {
  // The hostile files of the report this corpus answers, each at its exact bytes.
  c.add("reported", "csv of one space", c.as_motion(c.file("space.csv", " ")), Expect::BadInput);
  c.add("reported", "csv of blank lines", c.as_motion(c.file("blanks.csv", " \n\t\n  \n")),
        Expect::BadInput);
  c.add("reported", "csv header then blank line",
        c.as_motion(c.file("header_blank.csv", "A X A Y A Z\n \n")), Expect::BadInput);
  c.add("reported", "reference {\"keyposes\": [1e400]}",
        c.as_reference(c.file("e400.json", "{\"keyposes\": [1e400]}")), Expect::BadInput, "");
  const std::string eaf_head =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?><ANNOTATION_DOCUMENT><TIME_ORDER><TIME_SLOT "
      "TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1000\"/></TIME_ORDER><TIER TIER_ID=\"t\"><ANNOTATION>"
      "<ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"ts1\"><ANNOTATION_VALUE>";
  const std::string eaf_tail =
      "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER></ANNOTATION_DOCUMENT>";
  c.add("reported", "eaf label &#xD800;",
        c.as_reference(c.file("surrogate.eaf", eaf_head + "&#xD800;" + eaf_tail)),
        Expect::BadInput);
  c.add("reported", "eaf label Latin-1 byte",
        c.as_reference(c.file("latin1.eaf", eaf_head + "caf\xE9" + eaf_tail)), Expect::BadInput);
  c.add("reported", "session 1e400 key pose",
        c.as_session(c.file("kp_e400.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 1, \"time_s\": 1e400, \"status\": \"detected\"}]}}")),
        Expect::BadInput);
}

void garbage(Corpus& c) {
  std::mt19937 random(1919);
  auto noise = [&](std::size_t n) {
    std::string s(n, '\0');
    for (char& ch : s) ch = char(random());
    return s;
  };
  int k = 0;
  for (const std::string ext : {".c3d", ".bvh", ".csv", ".tsv", ".txt"}) {
    c.add("garbage", "random bytes" + ext,
          c.as_motion(c.file("noise" + std::to_string(++k) + ext, noise(4096))), Expect::BadInput);
    c.add("garbage", "zeros" + ext,
          c.as_motion(c.file("zeros" + std::to_string(k) + ext, std::string(4096, '\0'))),
          Expect::BadInput);
  }
  c.add("garbage", "random bytes .wav", c.as_audio(c.file("noise.wav", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes .amc", c.as_amc(c.file("noise.amc", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes .asf", c.as_skeleton(c.file("noise.asf", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes analysis", c.as_analysis(c.file("noise.json", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes session", c.as_session(c.path("noise.json")), Expect::BadInput);
  c.add("garbage", "random bytes reference .eaf", c.as_reference(c.file("noise.eaf", noise(4096))),
        Expect::BadInput);
  c.add("garbage", "random bytes reference .csv",
        c.as_reference(c.file("noise_ref.csv", noise(4096))), Expect::BadInput);
  c.add("garbage", "NUL inside JSON",
        c.as_session(c.file("nul.json", std::string("{\"schema\"\0:1}", 14))), Expect::BadInput);
  c.add("garbage", "session wrong types",
        c.as_session(c.file("types.json",
                            "{\"schema\": \"keypose.session/1\", \"inputs\": [], "
                            "\"annotations\": 5}")),
        Expect::BadInput);
  c.add("garbage", "session schema 99",
        c.as_session(c.file("v99.json", "{\"schema\": \"keypose.session/99\"}")), Expect::BadInput);
  c.add("garbage", "session schema /999999999999",
        c.as_session(c.file("vbig.json", "{\"schema\": \"keypose.session/999999999999\"}")),
        Expect::BadInput);
  c.add("garbage", "session duplicate ids",
        c.as_session(c.file("dup.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 1, \"time_s\": 1}, {\"id\": 1, \"time_s\": 2}]}}")),
        Expect::BadInput);
  c.add("garbage", "session id 2147483648",
        c.as_session(c.file("bigid.json",
                            "{\"schema\": \"keypose.session/1\", \"annotations\": {\"key_poses\": "
                            "[{\"id\": 2147483648, \"time_s\": 1}]}}")),
        Expect::BadInput);
  c.add("garbage", "session path {percent_encoded: %ZZ}",
        c.as_session(c.file("badpath.json",
                            "{\"schema\": \"keypose.session/1\", \"inputs\": {\"motion\": "
                            "{\"percent_encoded\": \"%ZZ\"}}}")),
        Expect::BadInput);
  c.add("garbage", "analysis motion path {percent_encoded: %}",
        c.as_analysis_export(c.file("badpath_analysis.json",
                                    "{\"schema\": \"keypose.analysis/1\", \"inputs\": {\"motion\": "
                                    "{\"percent_encoded\": \"%\"}}, \"keyposes\": []}")),
        Expect::BadInput);
  c.add("garbage", "analysis invalid UTF-8 string",
        c.as_analysis(
            c.file("badutf8.json", "{\"schema\": \"keypose.analysis/1\", \"x\": \"\xE9\"}")),
        Expect::BadInput);
  c.add("garbage", "params unknown key", c.as_params(c.file("unknown.json", "{\"nope\": 1}")),
        Expect::BadInput);
  c.add("garbage", "params preset bogus", c.as_params(c.file("preset.json", "{\"preset\": \"x\"}")),
        Expect::BadInput);
  c.add("garbage", "reference csv only a header",
        c.as_reference(c.file("header_only.csv", "time\n")), Expect::WorksOrBadInput);
  c.add("garbage", "reference audacity blank line cells",
        c.as_reference(c.file("tabs.txt", "\t\t\n")), Expect::BadInput);
  c.add("garbage", "eaf unknown slot",
        c.as_reference(c.file("slot.eaf",
                              "<ANNOTATION_DOCUMENT><TIME_ORDER/><TIER><ANNOTATION>"
                              "<ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"x\"/></ANNOTATION>"
                              "</TIER></ANNOTATION_DOCUMENT>")),
        Expect::BadInput);
  c.add("garbage", "eaf billion laughs",
        c.as_reference(c.file("laughs.eaf",
                              "<?xml version=\"1.0\"?><!DOCTYPE l [<!ENTITY a \"aaaaaaaaaa\">"
                              "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]><l>&b;</l>")),
        Expect::BadInput);
  c.add("garbage", "session whose motion is garbage",
        {"export", "--session",
         c.file("garbage_motion.json",
                "{\"schema\": \"keypose.session/1\", \"inputs\": "
                "{\"motion\": \"noise1.c3d\"}, \"annotations\": {}}"),
         "--format", "c3d-events", "--out", c.out("events.c3d")},
        Expect::BadInput);
  c.add("garbage", "session whose motion is missing",
        {"export", "--session",
         c.file("missing_motion.json",
                "{\"schema\": \"keypose.session/1\", \"inputs\": "
                "{\"motion\": \"nowhere.c3d\"}, \"annotations\": {}}"),
         "--format", "clips", "--out", c.out("clips")},
        Expect::BadInput);
}

std::vector<Case> make_corpus(Corpus& c) {
  truncations(c);
  empty_files(c);
  wrong_extensions(c);
  huge_counts(c);
  non_finite(c);
  deep_nesting(c);
  utf16(c);
  directories(c);
  names(c);
  bad_arguments(c);
  issue_cases(c);
  garbage(c);
  return c.cases;
}

}  // namespace kp::malformed
