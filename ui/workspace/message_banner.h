#pragma once
// Errors and notices shown inside the window (never a modal box that stops the work, never a
// crash): a coloured strip above the timeline with the message and a close button.
#include <QWidget>

class QAction;
class QLabel;
class QToolButton;

namespace kp::ui {

class MessageBanner : public QWidget {
  Q_OBJECT
public:
  enum class Kind { Error, Notice };
  explicit MessageBanner(QWidget* parent = nullptr);

  void show(Kind kind, const QString& text);
  // With a button for the action that deals with it (e.g. "Map markers…"); null = none.
  void show(Kind kind, const QString& text, QAction* action);
  QString text() const;
  Kind kind() const { return kind_; }

private:
  QLabel* label_;
  QToolButton* action_;
  QToolButton* close_;
  Kind kind_ = Kind::Notice;
};

}  // namespace kp::ui
