#include "workspace/time_readout.h"

#include <cmath>

#include <QEvent>
#include <QFontMetrics>
#include <QRegularExpression>

#include "time_cursor.h"

namespace kp::ui {

TimeReadout::TimeReadout(TimeCursor* cursor, QWidget* parent) : QLineEdit(parent), cursor_(cursor) {
  setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("00:00.000")) + 16);
  setMaximumWidth(fontMetrics().horizontalAdvance(QStringLiteral("000:00.000")) + 24);
  connect(cursor_, &TimeCursor::timeChanged, this, &TimeReadout::showTime);
  connect(this, &QLineEdit::returnPressed, this, &TimeReadout::commit);
  showTime(cursor_->time());
  retranslate();
}

QString TimeReadout::format(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  const long long ms = std::llround(seconds * 1000.0);
  return QStringLiteral("%1:%2.%3")
      .arg(ms / 60000)
      .arg((ms / 1000) % 60, 2, 10, QLatin1Char('0'))
      .arg(ms % 1000, 3, 10, QLatin1Char('0'));
}

std::optional<double> TimeReadout::parse(const QString& text) {
  static const QRegularExpression pattern(
      QStringLiteral("^\\s*(?:(\\d+):)?(\\d+(?:[.,]\\d*)?)\\s*(?:s)?\\s*$"));
  const QRegularExpressionMatch m = pattern.match(text);
  if (!m.hasMatch()) return std::nullopt;
  QString seconds_text = m.captured(2);
  seconds_text.replace(',', '.');
  bool ok = false;
  const double seconds = seconds_text.toDouble(&ok);
  if (!ok) return std::nullopt;
  const double minutes = m.captured(1).isEmpty() ? 0.0 : m.captured(1).toDouble();
  if (!m.captured(1).isEmpty() && seconds >= 60) return std::nullopt;
  return minutes * 60.0 + seconds;
}

void TimeReadout::showTime(double seconds) {
  if (hasFocus() && isModified()) return;  // the user is typing a time
  setText(format(seconds));
  setModified(false);
}

void TimeReadout::commit() {
  if (const std::optional<double> t = parse(text())) cursor_->setTime(*t);
  setModified(false);
  showTime(cursor_->time());
  selectAll();
}

void TimeReadout::focusOutEvent(QFocusEvent* event) {
  QLineEdit::focusOutEvent(event);
  setModified(false);
  showTime(cursor_->time());
}

void TimeReadout::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QLineEdit::changeEvent(event);
}

void TimeReadout::retranslate() {
  setAccessibleName(tr("Current time"));
  setToolTip(
      tr("The cursor's time (minutes:seconds.milliseconds). Type a time and press Return "
         "to go there."));
}

}  // namespace kp::ui
