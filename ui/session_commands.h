#pragma once
// The undo command of the session's own inputs (files, offset, method, tempo, thresholds and
// preset, motion import): the whole inputs before and after, so undo and redo restore exactly.
// Changes of the same value in quick succession (a threshold line or slider dragged, an offset
// nudged again and again) merge into the command before, so one gesture is one undo step.
#include <QElapsedTimer>
#include <QUndoCommand>

#include <string>

#include "annotation/session_file.h"

namespace kp::ui {

class ReviewSession;

class SessionInputsCommand : public QUndoCommand {
public:
  // merge_key: what the change touches ("offset", "parameters:rule.min_parts"); empty = never
  // merges.
  SessionInputsCommand(ReviewSession* session, Session before, Session after, const QString& text,
                       QString merge_key);
  void undo() override;
  void redo() override;
  int id() const override { return 0x5e55; }
  bool mergeWith(const QUndoCommand* other) override;
  // Whether this step opened `file` as the music or the motion.
  bool opens(const std::string& file) const;
  // The next undo takes the step back and deletes it (no redo): it opened a file that cannot be
  // read.
  void withdrawOnUndo() { withdraw_ = true; }

  // Two changes of the same thing less than this apart are one gesture.
  static constexpr int kMergeWindowMs = 1000;

private:
  ReviewSession* session_;
  Session before_, after_;
  QString merge_key_;
  QElapsedTimer last_change_;
  bool withdraw_ = false;
};

}  // namespace kp::ui
