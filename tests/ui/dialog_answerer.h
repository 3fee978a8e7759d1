#pragma once
// Answers the next message box a test expects, as a user would: it waits for the modal box with
// that object name to show, records that it was shown and clicks the button. A test checks
// shown() afterwards, so a prompt that never appeared fails the test.
#include <functional>

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QObject>
#include <QTimer>

class DialogAnswerer : public QObject {
public:
  // button: a standard button (Save, Discard, Cancel), or NoButton with `text` naming a custom
  // one ("&Recover").
  DialogAnswerer(QString object_name, QMessageBox::StandardButton button, QString text = {})
      : name_(std::move(object_name)), button_(button), text_(std::move(text)) {
    timer_.setInterval(30);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
    timer_.start();
  }
  bool shown() const { return shown_; }
  // Called when the box shows, before the button is clicked (to look at the window behind it).
  void onShown(std::function<void()> f) { on_shown_ = std::move(f); }
  QString message() const { return message_; }

private:
  void poll() {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != name_) return;
    shown_ = true;
    message_ = box->text();
    timer_.stop();
    if (on_shown_) on_shown_();
    QAbstractButton* b = button_ != QMessageBox::NoButton ? box->button(button_) : nullptr;
    for (QAbstractButton* candidate : box->buttons())
      if (!b && candidate->text() == text_) b = candidate;
    if (b) b->click();
  }

  QString name_;
  QMessageBox::StandardButton button_;
  QString text_;
  QTimer timer_;
  bool shown_ = false;
  QString message_;
  std::function<void()> on_shown_;
};
