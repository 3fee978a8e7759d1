// Malformed-file cases (corpus.h): directories and devices where files are expected, file names
// that are not UTF-8, and the bad arguments of every command.
#include "corpus.h"

namespace kp::malformed {

void directories(Corpus& c) {
  const std::string dir = c.path("folder.c3d");
  c.add("directory", "--motion DIR", c.as_motion(dir), Expect::BadInput);
  c.add("directory", "--audio DIR", c.as_audio(dir), Expect::BadInput);
  c.add("directory", "--skeleton DIR", c.as_skeleton(dir), Expect::BadInput);
  c.add("directory", "--params DIR", c.as_params(dir), Expect::BadInput);
  c.add("directory", "--analysis DIR", c.as_analysis(dir), Expect::BadInput);
  c.add("directory", "--reference DIR", c.as_reference(dir), Expect::BadInput);
  c.add("directory", "--session DIR", c.as_session(dir), Expect::BadInput);
  c.add("directory", "export --analysis DIR", c.as_analysis_export(dir), Expect::BadInput);
  c.add("directory", "analyze --out DIR",
        {"analyze", "--motion", c.good_amc_, "--out", c.path("out")}, Expect::BadInput);
  c.add("directory", "export --out DIR/missing/x.csv",
        {"export", "--session", c.good_session_, "--format", "csv", "--out",
         c.path("no/such/folder/x.csv")},
        Expect::BadInput);
  c.add("directory", "--motion /dev/null", c.as_motion("/dev/null"), Expect::BadInput);
  c.add("directory", "--reference /dev/zero (no extension)", c.as_reference("/dev/zero"),
        Expect::BadInput);
  c.add("directory", "--session /dev/zero", c.as_session("/dev/zero"), Expect::BadInput);
  c.add("directory", "missing motion", c.as_motion(c.path("missing.c3d")), Expect::BadInput);
  c.add("directory", "missing session", c.as_session(c.path("missing.json")), Expect::BadInput);
}

void names(Corpus& c) {
  const std::string c3d = read_bytes(shared("c3d/cmu_08_01_excerpt_motionx/08_01.c3d"));
  const std::string latin1 = c.file("caf\xE9.c3d", c3d);
  c.add("file names", "latin-1 name caf\\xE9.c3d", c.as_motion(latin1), Expect::Works,
        "\"percent_encoded\": \"");
  c.add("file names", "latin-1 name, bad file", c.as_motion(c.file("d\xE9j\xE0.c3d", "C3D")),
        Expect::BadInput);
  c.add("file names", "line break in name, bad file",
        c.as_motion(c.file("two\nlines.c3d", "not a c3d")), Expect::BadInput);
  c.add("file names", "utf-8 name 会津磐梯山.c3d", c.as_motion(c.file("会津磐梯山.c3d", c3d)),
        Expect::Works, "会津磐梯山.c3d");
  c.add("file names", "latin-1 analysis name",
        c.as_analysis(c.file("an\xE1lisis.json", Corpus::kGoodAnalysis)), Expect::Works);
  c.add("file names", "latin-1 name --json",
        {"evaluate", "--analysis", c.path("an\xE1lisis.json"), "--reference", c.good_reference_,
         "--json"},
        Expect::Works, "percent_encoded");
  c.add("file names", "latin-1 session export",
        {"export", "--session",
         c.file("s\xE9"
                "ance.json",
                Corpus::kGoodSession),
         "--format", "json", "--out",
         c.out("s\xE9"
               "ance_out.json")},
        Expect::Works);
  c.add("file names", "latin-1 reference name",
        c.as_reference(c.file("r\xE9"
                              "f.csv",
                              "time\n1.0\n")),
        Expect::Works);
  c.add("file names", "name with a leading dash", c.as_motion(c.file("-x.c3d", "no")),
        Expect::BadInput);
}

void bad_arguments(Corpus& c) {
  const auto A = Expect::BadArguments;
  c.add("bad arguments", "no arguments", {}, A);
  c.add("bad arguments", "unknown command", {"analyse"}, A);
  c.add("bad arguments", "analyze without inputs", {"analyze"}, A);
  c.add("bad arguments", "unknown option", {"analyze", "--motion", c.good_amc_, "--bogus", "1"}, A);
  c.add("bad arguments", "missing value", {"analyze", "--motion"}, A);
  c.add("bad arguments", "--offset abc", {"analyze", "--motion", c.good_amc_, "--offset", "abc"},
        A);
  c.add("bad arguments", "--offset nan", {"analyze", "--motion", c.good_amc_, "--offset", "nan"},
        A);
  c.add("bad arguments", "--offset 1e400",
        {"analyze", "--motion", c.good_amc_, "--offset", "1e400"}, A);
  c.add("bad arguments", "--tempo 0", {"analyze", "--motion", c.good_amc_, "--tempo", "0"}, A);
  c.add("bad arguments", "--tempo inf", {"analyze", "--motion", c.good_amc_, "--tempo", "inf"}, A);
  c.add("bad arguments", "--method foo", {"analyze", "--motion", c.good_amc_, "--method", "foo"},
        A);
  c.add("bad arguments", "--first-beat without --tempo",
        {"analyze", "--motion", c.good_amc_, "--first-beat", "1"}, A);
  c.add("bad arguments", "--skeleton without --motion",
        {"analyze", "--audio", c.good_amc_, "--skeleton", c.good_asf_}, A);
  c.add("bad arguments", "evaluate without --reference",
        {"evaluate", "--analysis", c.good_analysis_}, A);
  c.add("bad arguments", "--tolerance -1",
        {"evaluate", "--analysis", c.good_analysis_, "--reference", c.good_reference_,
         "--tolerance", "-1"},
        A);
  c.add("bad arguments", "export --format bogus",
        {"export", "--session", c.good_session_, "--format", "bogus", "--out", c.out("x")}, A);
  c.add("bad arguments", "export without --out",
        {"export", "--session", c.good_session_, "--format", "csv"}, A);
  c.add("bad arguments", "export --session and --analysis",
        {"export", "--session", c.good_session_, "--analysis", c.good_analysis_, "--format", "csv",
         "--out", c.out("y.csv")},
        A);
  c.add("bad arguments", "synth --duration -5",
        {"synth", "--out", c.out("synth"), "--duration", "-5"}, A);
  c.add("bad arguments", "synth --fps 1e9", {"synth", "--out", c.out("synth"), "--fps", "1e9"}, A);
  c.add("bad arguments", "non-UTF-8 command", {"\xE9\xE9"}, A);
  c.add("bad arguments", "empty option value", {"analyze", "--motion", c.good_amc_, "--offset", ""},
        A);
}

}  // namespace kp::malformed
