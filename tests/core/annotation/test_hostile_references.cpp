// ELAN files and analysis files that once made a session impossible to save or a name
// unreadable, at their exact bytes: a label holding &#xD800; (a surrogate, which no UTF-8 can
// hold) or a raw Latin-1 byte was accepted, and from then on every save and autosave failed with
// type_error.316; a motion path that is not UTF-8 must survive the analysis file.
#include <gtest/gtest.h>

#include <fstream>

#include "annotation/analysis_import.h"
#include "annotation/reference_import.h"
#include "annotation/session_file.h"
#include "common/file_error.h"
#include "export_fixture.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

const std::string kHead =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ANNOTATION_DOCUMENT>\n<TIME_ORDER><TIME_SLOT "
    "TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1000\"/></TIME_ORDER>\n<TIER TIER_ID=\"t\"><ANNOTATION>"
    "<ALIGNABLE_ANNOTATION TIME_SLOT_REF1=\"ts1\">\n<ANNOTATION_VALUE>";
const std::string kTail =
    "</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION></TIER></ANNOTATION_DOCUMENT>\n";

FileError import_error(const fs::path& p) {
  try {
    import_reference(p.string());
  } catch (const FileError& e) {
    return e;
  }
  ADD_FAILURE() << "imported " << p;
  return FileError("", "", "");
}

TEST(HostileReferences, SurrogateCharacterReferenceIsRefused) {
  const fs::path f = test::fresh_directory("hostile_eaf") / "surrogate.eaf";
  std::ofstream(f, std::ios::binary) << kHead << "&#xD800;" << kTail;
  const FileError e = import_error(f);
  EXPECT_EQ(e.file(), f.string());
  EXPECT_EQ(e.position(), "line 5");  // the line of the label
}

TEST(HostileReferences, RawLatin1ByteIsRefused) {
  const fs::path f = test::fresh_directory("hostile_latin1") / "latin1.eaf";
  std::ofstream(f, std::ios::binary) << kHead << "caf\xE9" << kTail;
  const FileError e = import_error(f);
  EXPECT_EQ(e.file(), f.string());
  EXPECT_EQ(e.position(), "line 5");  // the line of the label
  EXPECT_NE(e.reason().find("UTF-8"), std::string::npos) << e.what();
}

TEST(HostileReferences, AnImportedReferenceAlwaysLeavesTheSessionSavable) {
  const fs::path dir = test::fresh_directory("hostile_savable");
  const fs::path f = dir / "fine.eaf";
  std::ofstream(f, std::ios::binary) << kHead << "とめ &#x1F600; &#xE9;" << kTail;
  Session s;
  s.annotations.reference = import_reference(f.string());
  ASSERT_EQ(s.annotations.reference->labels.size(), 1u);
  EXPECT_EQ(s.annotations.reference->labels[0], "とめ \xF0\x9F\x98\x80 \xC3\xA9");
  const std::string path = (dir / "s.json").string();
  EXPECT_NO_THROW(write_session(path, s));
  EXPECT_EQ(read_session(path).annotations.reference, s.annotations.reference);
}

TEST(HostileReferences, NonUtf8MotionPathOfAnAnalysisFileReadsBack) {
  const fs::path dir = test::fresh_directory("hostile_path");
  const fs::path a = dir / "a.json";
  std::ofstream(a) << R"({"schema": "keypose.analysis/1", "inputs": {"audio": null,
      "motion": {"percent_encoded": "/data/caf%E9.c3d"}, "method": "motion"}, "keyposes": [1.0]})";
  const Session s = session_from_analysis_file(a.string());
  EXPECT_EQ(s.motion_path, "/data/caf\xE9.c3d");
  std::ofstream(a) << R"({"schema": "keypose.analysis/1", "inputs": {"motion": {"percent_encoded":
      "%E"}}, "keyposes": []})";
  try {
    session_from_analysis_file(a.string());
    ADD_FAILURE() << "accepted a broken escape";
  } catch (const FileError& e) {
    EXPECT_EQ(e.position(), "inputs.motion.percent_encoded") << e.what();
  }
}

TEST(HostileReferences, NonUtf8PathsOfASessionAreSavedEscapedAndReadBack) {
  // Found by the analysis_file fuzzer: an analysis naming a Latin-1 file imported fine, but the
  // session made of it could not be saved (type_error.316).
  const fs::path dir = test::fresh_directory("hostile_session_path");
  Session s;
  s.motion_path = (dir / "caf\xE9.c3d").string();
  s.music_path = (dir / "m\xFAsica.wav").string();
  s.recovery_of = (dir /
                   "s\xE9"
                   "ance.json")
                      .string();
  s.annotations.reference = ReferenceAnnotation{(dir / "r\xE9"
                                                       "f.eaf")
                                                    .string(),
                                                "eaf",
                                                {1.0},
                                                {""}};
  const std::string path = (dir / "s.json").string();
  const std::string text = session_to_text(s, path);
  EXPECT_NE(text.find(R"("motion": {
      "percent_encoded": "caf%E9.c3d")"),
            std::string::npos)
      << text;
  write_session(path, s);
  const Session back = read_session(path);
  EXPECT_EQ(back.motion_path, s.motion_path);
  EXPECT_EQ(back.music_path, s.music_path);
  EXPECT_EQ(back.recovery_of, s.recovery_of);
  EXPECT_EQ(back.annotations.reference, s.annotations.reference);
}

}  // namespace
}  // namespace kp
