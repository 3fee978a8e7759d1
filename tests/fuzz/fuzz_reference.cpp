// A reference annotation in one format (KP_FUZZ_REFERENCE_NAME's extension: .json, .csv, .tsv,
// .txt or .eaf) as the application imports it (import_reference, which also serves `keypose
// evaluate`'s formats through core/eval); an imported reference must leave the session savable.
#include <algorithm>
#include <cmath>

#include "annotation/reference_import.h"
#include "annotation/session_file.h"
#include "eval/key_pose_reference.h"
#include "fuzz_input.h"

#ifndef KP_FUZZ_REFERENCE_NAME
#error "KP_FUZZ_REFERENCE_NAME (e.g. \"ref.csv\") must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path =
      kp::fuzz::write_input(KP_FUZZ_REFERENCE_NAME, kp::fuzz::as_text(data, size));
  return kp::fuzz::expect_file_error_only([&] {
    const kp::ReferenceAnnotation r = kp::import_reference(path);
    kp::fuzz::require(std::is_sorted(r.times_s.begin(), r.times_s.end()), "times ascending");
    kp::fuzz::require(r.labels.empty() || r.labels.size() == r.times_s.size(),
                      "one label per time");
    for (const double t : r.times_s) kp::fuzz::require(std::isfinite(t), "finite times");
    kp::Session session;
    session.annotations.reference = r;
    const std::string session_path = path + ".session.json";
    const kp::Session again =
        kp::session_from_text(kp::session_to_text(session, session_path), session_path);
    kp::fuzz::require(again.annotations.reference.has_value(), "the reference is saved");
  });
}
