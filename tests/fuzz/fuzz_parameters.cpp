// A parameters file (`keypose analyze --params`, the tuning presets): read as the command line
// reads it; parameters that were accepted survive to_json -> from_json unchanged.
#include "analysis/analysis_json.h"
#include "analysis/parameters.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = kp::fuzz::write_input("fuzz.params.json", kp::fuzz::as_text(data, size));
  return kp::fuzz::expect_file_error_only([&] {
    const nlohmann::json j = kp::read_json_file(path);
    kp::Parameters p;
    try {
      p = kp::Parameters::from_json(j);
    } catch (const std::invalid_argument&) {
      return;  // the documented refusal (the command line names the file with it)
    }
    const kp::Parameters again = kp::Parameters::from_json(p.to_json());
    kp::fuzz::require(again.to_json() == p.to_json(), "parameters survive a round trip");
  });
}
