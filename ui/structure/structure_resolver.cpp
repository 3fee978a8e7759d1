#include "structure/structure_resolver.h"

#include "annotation/structure_decisions.h"
#include "review/key_pose_model.h"
#include "review_session.h"

namespace kp::ui {

StructureResolver::StructureResolver(ReviewSession* session, QObject* parent)
    : QObject(parent), session_(session), structure_(std::make_shared<const DanceStructure>()) {
  timer_.setSingleShot(true);
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &StructureResolver::resolveNow);
  KeyPoseModel* review = session_->review();
  // Whatever changes the primitives or the decisions: key poses added, removed, moved, rejected
  // or restored; a decision made or undone; a new document.
  connect(review, &KeyPoseModel::keyPosesChanged, this, &StructureResolver::schedule);
  connect(review, &KeyPoseModel::keyPoseChanged, this, &StructureResolver::schedule);
  connect(review, &KeyPoseModel::structureDecisionsChanged, this, &StructureResolver::schedule);
  connect(review, &KeyPoseModel::documentReset, this, &StructureResolver::schedule);
  connect(session_, &ReviewSession::parametersChanged, this, &StructureResolver::schedule);
}

void StructureResolver::setSnapshot(std::shared_ptr<const AnalysisSnapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  schedule();
}

void StructureResolver::schedule() {
  timer_.start();
}

void StructureResolver::resolveNow() {
  timer_.stop();
  // Without the processed motion (no analysis yet, or one without a body) the document keeps
  // the structure it was saved with.
  if (!snapshot_ || !snapshot_->processed || !snapshot_->body || !snapshot_->result) return;
  // A drag moves a key pose many times a second: resolved once, when it ends (an undo step,
  // which announces the key pose again).
  if (session_->review()->dragging()) return;
  const AnnotationDocument& document = session_->review()->document();
  std::vector<Segment> segments;
  for (const Primitive& p : motion_primitives(document)) segments.push_back({p.start_s, p.end_s});
  DanceStructure detected;
  if (int(segments.size()) <= kMaxPrimitives) {
    const BeatTrack& beats = snapshot_->result->beats;
    detected =
        classify_primitives(*snapshot_->processed, segments,
                            beats.times_s.empty() ? nullptr : &beats, session_->parameters());
  }
  auto resolved = std::make_shared<const DanceStructure>(
      resolve_structure(detected, document.structure_decisions,
                        session_->parameters().get("structure.mirror_ratio")));
  session_->review()->applyStructure(structure_primitives(*resolved));
  structure_ = std::move(resolved);
  emit structureChanged(structure_);
}

template <typename Edit>
void StructureResolver::edit(Edit make_decisions, const QString& text) {
  resolveNow();  // the indices the dock gave are into the structure as shown now
  KeyPoseModel* review = session_->review();
  review->setStructureDecisions(make_decisions(*structure_, review->document().structure_decisions),
                                text);
}

void StructureResolver::mergeClasses(int from_class, int into_class) {
  edit([&](const auto& s, const auto& d) { return merge_classes(s, d, from_class, into_class); },
       tr("Merge movement classes"));
}

void StructureResolver::splitClass(const std::vector<int>& occurrences) {
  edit([&](const auto& s, const auto& d) { return split_class(s, d, occurrences); },
       tr("Split movement class"));
}

void StructureResolver::moveOccurrence(int occurrence, int into_class) {
  edit([&](const auto& s, const auto& d) { return move_occurrence(s, d, occurrence, into_class); },
       tr("Move primitive to class"));
}

void StructureResolver::nameClass(int class_index, const QString& name) {
  const std::string text = name.simplified().toStdString();
  edit([&](const auto& s, const auto& d) { return name_class(s, d, class_index, text); },
       tr("Name movement class"));
}

}  // namespace kp::ui
