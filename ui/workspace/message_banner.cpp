#include "workspace/message_banner.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace kp::ui {

MessageBanner::MessageBanner(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      action_(new QToolButton(this)),
      close_(new QToolButton(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->addWidget(label_, 1);
  layout->addWidget(action_);
  layout->addWidget(close_);
  action_->hide();
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  close_->setText(QStringLiteral("×"));
  close_->setAccessibleName(tr("Close the message"));
  action_->setAccessibleName(tr("What to do about the message"));
  setAccessibleName(tr("Message"));
  setAutoFillBackground(true);
  connect(close_, &QToolButton::clicked, this, &QWidget::hide);
  hide();
}

void MessageBanner::show(Kind kind, const QString& text) {
  show(kind, text, nullptr);
}

void MessageBanner::show(Kind kind, const QString& text, QAction* action) {
  action_->setDefaultAction(action);
  action_->setVisible(action != nullptr);
  // Named as its action is (a tool button takes the action's text, not its accessible name).
  action_->setAccessibleName(action ? QString(action->text()).remove(QLatin1Char('&'))
                                    : tr("What to do about the message"));
  kind_ = kind;
  label_->setText(text);
  QPalette p = palette();
  p.setColor(QPalette::Window, kind == Kind::Error ? QColor(250, 215, 210) : QColor(220, 232, 250));
  p.setColor(QPalette::WindowText, Qt::black);
  setPalette(p);
  label_->setPalette(p);
  QWidget::show();
}

QString MessageBanner::text() const {
  return isHidden() ? QString() : label_->text();
}

}  // namespace kp::ui
