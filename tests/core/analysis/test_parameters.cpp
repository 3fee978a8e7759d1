#include "analysis/parameters.h"

#include <set>

#include <gtest/gtest.h>

namespace kp {
namespace {

TEST(ParameterSpecs, EveryRowIsCompleteAndItsDefaultsInRange) {
  std::set<std::string> keys;
  for (const auto& s : parameter_specs()) {
    EXPECT_TRUE(keys.insert(s.key).second) << "duplicate " << s.key;
    EXPECT_FALSE(s.unit.empty()) << s.key;
    EXPECT_FALSE(s.label.empty()) << s.key;
    EXPECT_FALSE(s.description.empty()) << s.key;
    EXPECT_LT(s.min, s.max) << s.key;
    EXPECT_GE(s.default_value, s.min) << s.key;
    EXPECT_LE(s.default_value, s.max) << s.key;
    EXPECT_GE(s.paper_value, s.min) << s.key;
    EXPECT_LE(s.paper_value, s.max) << s.key;
    EXPECT_EQ(find_parameter_spec(s.key), &s);
  }
  EXPECT_EQ(find_parameter_spec("no.such"), nullptr);
  // The paper's stated values.
  EXPECT_DOUBLE_EQ(find_parameter_spec("rule.beat_window")->paper_value, 0.1);
  EXPECT_DOUBLE_EQ(find_parameter_spec("rule.min_limbs")->paper_value, 2);
}

TEST(Parameters, PresetsDifferWhereTheyShould) {
  const Parameters d, paper = Parameters::preset("paper");
  EXPECT_EQ(d.variant(), "default");
  EXPECT_EQ(paper.variant(), "paper");
  EXPECT_EQ(Parameters::preset("default"), d);
  EXPECT_LT(Parameters::preset("fast").get("hands.stop_ratio") - 1e-9,
            Parameters::preset("fast").get("hands.stop_ratio"));
  EXPECT_GT(Parameters::preset("fast").get("beats.min_bpm"),
            Parameters::preset("slow").get("beats.min_bpm"));
  EXPECT_THROW(Parameters::preset("medium"), std::invalid_argument);
  for (const auto& name : Parameters::preset_names()) EXPECT_NO_THROW(Parameters::preset(name));
}

TEST(Parameters, SetClampsAndRejectsUnknownKeys) {
  Parameters p;
  p.set("rule.beat_window", 5.0);
  EXPECT_DOUBLE_EQ(p.get("rule.beat_window"), find_parameter_spec("rule.beat_window")->max);
  EXPECT_THROW(p.set("rule.nothing", 1.0), std::invalid_argument);
  EXPECT_THROW(p.get("rule.nothing"), std::invalid_argument);
  EXPECT_THROW(p.set("rule.beat_window", std::nan("")), std::invalid_argument);
}

TEST(Parameters, JsonRoundTripAndClearErrors) {
  Parameters p = Parameters::preset("paper");
  p.set("hands.stop_ratio", 0.22);
  EXPECT_EQ(Parameters::from_json(p.to_json()), p);
  const Parameters flat = Parameters::from_json({{"preset", "fast"}, {"com.stop_ratio", 0.3}});
  EXPECT_DOUBLE_EQ(flat.get("com.stop_ratio"), 0.3);
  EXPECT_DOUBLE_EQ(flat.get("beats.min_bpm"), Parameters::preset("fast").get("beats.min_bpm"));
  try {
    Parameters::from_json({{"values", {{"hands.stop_ratio", 9.0}}}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hands.stop_ratio"), std::string::npos);
  }
  EXPECT_THROW(Parameters::from_json({{"hands.stopratio", 0.1}}), std::invalid_argument);
  EXPECT_THROW(Parameters::from_json({{"hands.stop_ratio", "0.1"}}), std::invalid_argument);
  EXPECT_THROW(Parameters::from_json({{"variant", "best"}}), std::invalid_argument);
  EXPECT_THROW(Parameters::from_json(nlohmann::json::array()), std::invalid_argument);
}

}  // namespace
}  // namespace kp
