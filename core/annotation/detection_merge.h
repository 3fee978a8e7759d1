#pragma once
// Re-running detection over a reviewed document (docs/architecture.md: "Re-running detection keeps
// accepted, moved and added key poses unless told to overwrite"; Mokka's "overwrite or append").
//
// The detection is derived (from the files and the thresholds); the master's decisions are the
// document's own. Merging applies the decisions over the newest detection by identity:
// KeepDecisions: every key pose the master decided on (accepted, moved, added, rejected, or given
// a note) stays as it is; the old "detected" ones are replaced by the new detection; a new
// detection within `match_window_s` of a kept decision (within a quarter beat of one the master
// added) is the same key pose and is not added again (a rejected one stays rejected, so the
// master is not asked twice); a tombstone (a deleted detected key pose) suppresses the detection
// nearest it within a quarter of the local beat period (parts only break ties: a threshold change
// can change which parts a detection lists).
// A new detection takes the id of the old detected key pose within a quarter beat of it, so ids
// are stable across re-runs; one where an earlier re-run dropped a detection takes that one's id
// back (a threshold changed and changed back gives the same ids;
// AnnotationDocument::retire_detected_key_pose).
// Beats: hand-edited beats stay, detected ones are replaced (keeping their ids the same way), a
// detected beat the master deleted stays deleted, and a new beat near an edited one is dropped.
// Overwrite: everything becomes the new detection (notes on the timeline and the reference stay;
// tombstones go).
//
// The provenance (parameters, program version, method, beat source) follows the detection; its
// date is left alone unless one is given: the session stamps it when it is saved.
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
  int suppressed = 0;  // new detections dropped because the master deleted them (tombstones)
};

// A fresh document from an analysis (all key poses "detected"). date: ISO 8601, "" = now (UTC).
AnnotationDocument document_from_analysis(const AnalysisResult& result,
                                          const std::string& date = {});

// Merges `result` into `document` in place. match_window_s <= 0 means "half the local beat
// period of the new detection". date: the provenance date to set ("" = keep the document's).
MergeReport merge_detection(AnnotationDocument& document, const AnalysisResult& result,
                            MergePolicy policy, double match_window_s = 0.0,
                            const std::string& date = {});

// The current time in UTC as ISO 8601 ("2026-12-14T18:06:07Z").
std::string utc_now_iso8601();

}  // namespace kp
