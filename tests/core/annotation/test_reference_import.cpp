// Importers: a round trip through every exporter, files as ELAN and Audacity write them, Japanese
// file names, malformed files, and the score against a reference.
#include <gtest/gtest.h>

#include "annotation/reference_import.h"
#include "annotation/session_file.h"
#include "annotation/xml_reader.h"
#include "common/file_error.h"
#include "export_fixture.h"

namespace kp {
namespace {
namespace fs = std::filesystem;

std::vector<double> active_times(const AnnotationDocument& d) {
  return d.active_key_pose_times();
}

void expect_times(const std::vector<double>& actual, const std::vector<double>& expected,
                  double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_NEAR(actual[i], expected[i], tolerance) << i;
}

std::string error_of(const fs::path& p) {
  try {
    import_reference(p.string());
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReferenceImport, RoundTripThroughEveryExporterWithJapaneseNames) {
  const fs::path dir = test::fresh_directory("roundtrip") / "会津磐梯山";
  fs::create_directories(dir);
  const AnnotationDocument d = test::reviewed_document();
  const auto source = test::reviewed_source();
  write_key_poses_csv((dir / "会津磐梯山.csv").string(), d, source);
  write_key_poses_json((dir / "会津磐梯山.json").string(), d, source);
  write_audacity_labels((dir / "会津磐梯山.txt").string(), d);
  write_elan_eaf((dir / "会津磐梯山.eaf").string(), d, source);
  Session session;
  session.annotations = d;
  write_session((dir / "会津磐梯山_session.json").string(), session);

  const auto expected = active_times(d);  // 0.512 1.216 2.624 3.1 (1.92 was rejected)
  ASSERT_EQ(expected.size(), 4u);
  const ReferenceAnnotation csv = import_reference((dir / "会津磐梯山.csv").string());
  EXPECT_EQ(csv.format, "csv");
  expect_times(csv.times_s, expected, 1e-9);
  const ReferenceAnnotation json = import_reference((dir / "会津磐梯山.json").string());
  EXPECT_EQ(json.format, "json");
  expect_times(json.times_s, expected, 1e-9);
  const ReferenceAnnotation labels = import_reference((dir / "会津磐梯山.txt").string());
  EXPECT_EQ(labels.format, "audacity");
  expect_times(labels.times_s, expected, 1e-9);
  const ReferenceAnnotation eaf = import_reference((dir / "会津磐梯山.eaf").string());
  EXPECT_EQ(eaf.format, "eaf");
  // The key pose tier of our own file (not the beats or the structure), by default or by name.
  expect_times(eaf.times_s, expected, 0.0005);
  const ReferenceAnnotation keyposes =
      read_elan_reference((dir / "会津磐梯山.eaf").string(), "keyposes");
  expect_times(keyposes.times_s, expected, 0.0005);  // ELAN keeps milliseconds
  EXPECT_EQ(keyposes.labels[3], "added: 手を合わせる");
  EXPECT_EQ(keyposes.labels[1], "moved: arms \"high\", then down");
  const ReferenceAnnotation from_session =
      import_reference((dir / "会津磐梯山_session.json").string());
  expect_times(from_session.times_s, expected, 1e-12);
  EXPECT_EQ(from_session.labels[3], "手を合わせる");
}

TEST(ReferenceImport, ElanFileAsElanWritesIt) {
  const fs::path dir = test::fresh_directory("elan");
  const fs::path f = dir / "master.eaf";
  std::ofstream(f) << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- written by ELAN 6.7 -->
<ANNOTATION_DOCUMENT AUTHOR="" DATE="2024-03-01T10:20:30+09:00" FORMAT="3.0" VERSION="3.0"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds">
        <MEDIA_DESCRIPTOR MEDIA_URL="file:///C:/dance.mp4" MIME_TYPE="video/mp4"/>
        <PROPERTY NAME="URN">urn:nl-mpi-tools-elan-eaf:0b6c</PROPERTY>
    </HEADER>
    <TIME_ORDER>
        <TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="2410"/>
        <TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="2600"/>
        <TIME_SLOT TIME_SLOT_ID="ts3"/>
        <TIME_SLOT TIME_SLOT_ID="ts4" TIME_VALUE="3900"/>
        <TIME_SLOT TIME_SLOT_ID="ts5" TIME_VALUE="1200"/>
        <TIME_SLOT TIME_SLOT_ID="ts6" TIME_VALUE="1300"/>
    </TIME_ORDER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="とめ" PARTICIPANT="master">
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2">
                <ANNOTATION_VALUE>手 &amp; 足 &#x6B62;</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a2" TIME_SLOT_REF1="ts3" TIME_SLOT_REF2="ts4">
                <ANNOTATION_VALUE>unaligned start</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a3" TIME_SLOT_REF1="ts5" TIME_SLOT_REF2="ts6">
                <ANNOTATION_VALUE><![CDATA[<first>]]></ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
    </TIER>
    <TIER LINGUISTIC_TYPE_REF="ref" PARENT_REF="とめ" TIER_ID="comment">
        <ANNOTATION>
            <REF_ANNOTATION ANNOTATION_ID="a4" ANNOTATION_REF="a1">
                <ANNOTATION_VALUE>a comment</ANNOTATION_VALUE>
            </REF_ANNOTATION>
        </ANNOTATION>
    </TIER>
    <LINGUISTIC_TYPE GRAPHIC_REFERENCES="false" LINGUISTIC_TYPE_ID="default-lt" TIME_ALIGNABLE="true"/>
    <CONSTRAINT DESCRIPTION="Time subdivision" STEREOTYPE="Time_Subdivision"/>
</ANNOTATION_DOCUMENT>
)";
  const ReferenceAnnotation r = import_reference(f.string());
  EXPECT_EQ(r.times_s, (std::vector<double>{1.2, 2.41}));
  EXPECT_EQ(r.labels, (std::vector<std::string>{"<first>", "手 & 足 止"}));
  EXPECT_EQ(read_elan_reference(f.string(), "とめ").times_s.size(), 2u);
  EXPECT_THROW(read_elan_reference(f.string(), "none"), FileError);
}

TEST(ReferenceImport, MalformedFilesGiveOneClearError) {
  const fs::path dir = test::fresh_directory("bad");
  const fs::path f = dir / "bad.eaf";
  std::ofstream(f) << "<ANNOTATION_DOCUMENT>\n<TIME_ORDER>\n</TIER>\n";
  EXPECT_EQ(error_of(f), f.string() + " (line 3): malformed XML: mismatched tag");
  std::ofstream(f) << "<ANNOTATION_DOCUMENT><TIME_ORDER><TIME_SLOT TIME_SLOT_ID=\"ts1\" "
                      "TIME_VALUE=\"1.5\"/></TIME_ORDER></ANNOTATION_DOCUMENT>";
  EXPECT_EQ(error_of(f), f.string() +
                             " (line 1): TIME_VALUE \"1.5\" is not a whole number of "
                             "milliseconds");
  std::ofstream(f) << "<ANNOTATION_DOCUMENT><TIME_ORDER/><TIER><ANNOTATION><ALIGNABLE_ANNOTATION "
                      "TIME_SLOT_REF1=\"ts9\"/></ANNOTATION></TIER></ANNOTATION_DOCUMENT>";
  EXPECT_EQ(error_of(f), f.string() + " (line 1): annotation refers to an unknown time slot");
  std::ofstream(f) << "<html></html>";
  EXPECT_EQ(error_of(f), f.string() + " (line 1): not an ELAN file (root <html>)");
  std::ofstream(f) << "";
  EXPECT_EQ(error_of(f), f.string() + " (line 1): malformed XML: no element found");
  const fs::path s = dir / "s.json";
  std::ofstream(s) << R"({"schema": "keypose.session/1", "annotations": {"key_poses": 5}})";
  EXPECT_EQ(error_of(s), s.string() + " (annotations.key_poses): expected an array");
  const fs::path c = dir / "c.csv";
  std::ofstream(c) << "time_s\n1.0\nabc\n";
  EXPECT_NE(error_of(c).find("line 3"), std::string::npos) << error_of(c);
}

TEST(XmlReader, EntitiesCommentsAndLimits) {
  const XmlElement e = parse_xml(
      "\xEF\xBB\xBF<?xml version='1.0'?><!DOCTYPE a [<!ELEMENT a ANY>]><a x='1 &lt; 2'>"
      "t<!-- c --><b/>&#65;&#x3042;</a>",
      "f.xml");
  EXPECT_EQ(e.name, "a");
  EXPECT_EQ(*e.attribute("x"), "1 < 2");
  EXPECT_EQ(e.text, "tAあ");
  EXPECT_EQ(e.children.size(), 1u);
  EXPECT_EQ(e.attribute("y"), nullptr);
  EXPECT_THROW(parse_xml("<a>&bogus;</a>", "f"), FileError);
  EXPECT_THROW(parse_xml("<a x=1/>", "f"), FileError);
  EXPECT_THROW(parse_xml("<a><b></a>", "f"), FileError);
  EXPECT_THROW(parse_xml("<a/><b/>", "f"), FileError);
  EXPECT_THROW(parse_xml("<a><!-- never closed", "f"), FileError);
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  try {
    parse_xml(deep, "deep.xml");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.reason(), "malformed XML: elements nested too deeply");
  }
  EXPECT_EQ(xml_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&apos;");
}

// What XML forbids is refused, wherever it is, with the line; what it allows is read.
TEST(XmlReader, RejectsWhatXmlForbids) {
  const auto reason = [](const std::string& text) {
    try {
      parse_xml(text, "f.eaf");
    } catch (const FileError& e) {
      return e.position() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(reason("<a>\n&#xD800;</a>"),
            "line 2: malformed XML: reference to invalid character number");
  EXPECT_EQ(reason("<a x='&#0;'/>"),
            "line 1: malformed XML: reference to invalid character number");
  EXPECT_EQ(reason("<a>caf\xE9</a>"),
            "line 1: malformed XML: not UTF-8 text (a byte that is not part of a UTF-8 character, "
            "e.g. Latin-1 or UTF-16)");
  EXPECT_EQ(reason("<a>\x01</a>"), "line 1: malformed XML: not well-formed (invalid token)");
  EXPECT_EQ(reason("<!DOCTYPE a [<!ENTITY e 'x'>]><a>&e;</a>"),
            "line 1: malformed XML: entity declarations are not allowed");
  EXPECT_EQ(reason("<a>&bogus;</a>"), "line 1: malformed XML: undefined entity");
  // The document's declared encoding is honoured: Latin-1 bytes are fine in a Latin-1 file.
  EXPECT_EQ(parse_xml("<?xml version='1.0' encoding='ISO-8859-1'?><a>caf\xE9</a>", "f").text,
            "caf\xC3\xA9");
  EXPECT_EQ(parse_xml("<a><![CDATA[<x> & y]]><?pi z?></a>", "f").text, "<x> & y");
}

// The writer's escaping always gives XML that the reader takes back unchanged.
TEST(XmlReader, EscapedTextRoundTrips) {
  const std::string text = "tab\there\nline\r\"q\" 'a' <b> & 手";
  const XmlElement e =
      parse_xml("<a v=\"" + xml_escape(text) + "\">" + xml_escape(text) + "</a>", "f");
  EXPECT_EQ(*e.attribute("v"), text);
  EXPECT_EQ(e.text, text);
  // Control characters and broken UTF-8 cannot be in XML: U+FFFD in their place.
  EXPECT_EQ(xml_escape(std::string("a\x01"
                                   "b\xFF"
                                   "c",
                                   5)),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD"
            "c");
  EXPECT_NO_THROW(parse_xml("<a>" + xml_escape(std::string("\x01\xC3", 2)) + "</a>", "f"));
}

TEST(ReferenceImport, ScoreAgainstTheReference) {
  AnnotationDocument d = test::reviewed_document();  // active: 0.512 1.216 2.624 3.1; period 0.704
  EXPECT_EQ(score_against_reference(d).reference_count, 0);
  d.reference = ReferenceAnnotation{"m.csv", "csv", {0.5, 1.25, 1.92, 2.3, 3.0}, {}};
  // Default tolerance = 0.704 / 4 = 0.176: 0.512~0.5, 1.216~1.25, 3.1~3.0 match; 2.624 is 0.324
  // from 2.3 (a false detection); 1.92 and 2.3 are missed (1.92 was rejected by the master).
  const KeyPoseScore s = score_against_reference(d);
  EXPECT_EQ(s.reference_count, 5);
  EXPECT_EQ(s.detected_count, 4);
  EXPECT_EQ(s.hits, 3);
  EXPECT_EQ(s.false_detections, 1);
  EXPECT_EQ(s.misses, 2);
  EXPECT_DOUBLE_EQ(s.detection_rate, 0.6);
  EXPECT_DOUBLE_EQ(s.f1, 6.0 / 9.0);
  // A wider tolerance makes 2.624 match 2.3.
  EXPECT_EQ(score_against_reference(d, 0.35).hits, 4);
}

}  // namespace
}  // namespace kp
