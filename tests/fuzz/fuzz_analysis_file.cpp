// An analysis file (keypose.analysis/1) as both of its readers take it: `keypose evaluate`'s
// summary and the import as a session (`keypose export --analysis`, the application), which
// must then be writable as a session.
#include "analysis/analysis_json.h"
#include "annotation/analysis_import.h"
#include "annotation/session_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path =
      kp::fuzz::write_input("fuzz.analysis.json", kp::fuzz::as_text(data, size));
  kp::fuzz::expect_file_error_only([&] { kp::read_analysis_summary(path); });
  return kp::fuzz::expect_file_error_only([&] {
    const kp::Session session = kp::session_from_analysis_file(path);
    kp::session_to_text(session, path + ".session.json");
  });
}
