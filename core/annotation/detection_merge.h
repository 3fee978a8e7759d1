#pragma once
// Re-running detection over a reviewed document (DESIGN.md: "Re-running detection keeps accepted,
// moved and added key poses unless told to overwrite"; Mokka's "overwrite or append").
//
// KeepDecisions: every key pose the master decided on (accepted, moved, added, rejected) stays as
// it is; the old "detected" ones are replaced by the new detection; a new detection within
// `match_window_s` of a kept decision is the same key pose and is not added again (a rejected one
// stays rejected, so the master is not asked twice). Beats: hand-edited beats stay, detected ones
// are replaced, a detected beat the master deleted stays deleted, and a new beat near an edited
// one is dropped.
// Overwrite: everything becomes the new detection (notes on the timeline and the reference stay).
#include <string>

#include "analysis/analysis_result.h"
#include "annotation/annotation_document.h"

namespace kp {

enum class MergePolicy { KeepDecisions, Overwrite };

struct MergeReport {
  int kept = 0;        // decisions kept
  int replaced = 0;    // old detected key poses dropped
  int added = 0;       // new detected key poses inserted
  int duplicates = 0;  // new detections dropped because a kept decision is there
};

// A fresh document from an analysis (all key poses "detected"). date: ISO 8601, "" = now (UTC).
AnnotationDocument document_from_analysis(const AnalysisResult& result,
                                          const std::string& date = {});

// Merges `result` into `document` in place. match_window_s <= 0 means "t_rhythm / 2 of the new
// detection, or 0.1 s when there is no beat period".
MergeReport merge_detection(AnnotationDocument& document, const AnalysisResult& result,
                            MergePolicy policy, double match_window_s = 0.0,
                            const std::string& date = {});

// The current time in UTC as ISO 8601 ("2026-12-14T18:06:07Z").
std::string utc_now_iso8601();

}  // namespace kp
