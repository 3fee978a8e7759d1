// Paths in JSON whatever their bytes (common/path_json.h): UTF-8 stays a plain string, anything
// else round-trips through {"percent_encoded": ...}; readable text for people.
#include <gtest/gtest.h>

#include "common/path_json.h"

namespace kp {
namespace {

TEST(PathJson, Utf8PathsStayPlainStrings) {
  for (const std::string p : {"", "/data/female.c3d", "../audio/会津磐梯山.wav", "a%20b.c3d"}) {
    const nlohmann::json j = path_to_json(p);
    ASSERT_TRUE(j.is_string()) << p;
    EXPECT_EQ(j.get<std::string>(), p);
    EXPECT_EQ(path_from_json(j, "inputs.motion"), p);
  }
}

TEST(PathJson, NonUtf8PathsRoundTripThroughTheEscapedForm) {
  const std::string latin1 = "/data/caf\xE9.c3d";  // café in Latin-1
  const nlohmann::json j = path_to_json(latin1);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.dump(), R"({"percent_encoded":"/data/caf%E9.c3d"})");
  EXPECT_EQ(path_from_json(nlohmann::json::parse(j.dump()), "x"), latin1);
  // Every byte value, including '%', controls and a cut UTF-8 sequence, comes back.
  std::string all;
  for (int b = 1; b < 256; ++b) all += char(b);
  all += "%41\xE4\xBC";
  EXPECT_EQ(path_from_json(nlohmann::json::parse(path_to_json(all).dump()), "x"), all);
}

TEST(PathJson, MalformedEscapedFormsNameTheField) {
  for (const char* text : {R"({"percent_encoded": "%G1"})", R"({"percent_encoded": "ab%4"})",
                           R"({"percent_encoded": 5})", R"({"other": "x"})", "5", "null"}) {
    try {
      path_from_json(nlohmann::json::parse(text), "inputs.motion");
      ADD_FAILURE() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("inputs.motion", 0), 0u) << e.what();
    }
  }
}

TEST(PathJson, Utf8Validation) {
  EXPECT_TRUE(is_valid_utf8("とめ"));
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));      // U+D800, a surrogate
  EXPECT_FALSE(is_valid_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(is_valid_utf8("caf\xE9"));
  EXPECT_EQ(valid_utf8_prefix("ab\xE9z"), 2u);
}

TEST(PathJson, ReadableTextShowsForeignBytesAsEscapes) {
  EXPECT_EQ(readable_text("caf\xE9.c3d"), "caf\\xE9.c3d");
  EXPECT_EQ(readable_text("会津.c3d"), "会津.c3d");
  EXPECT_TRUE(is_valid_utf8(readable_text("\xFF\xFE\x80")));
}

TEST(PathJson, JsonTextNeverThrows) {
  const nlohmann::json j = {{"label", std::string("caf\xE9")}};
  EXPECT_THROW(j.dump(), nlohmann::json::type_error);
  EXPECT_EQ(json_text(j, -1), "{\"label\":\"caf\xEF\xBF\xBD\"}");
}

}  // namespace
}  // namespace kp
