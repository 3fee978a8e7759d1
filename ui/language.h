#pragma once
// The interface language: English is the source; Japanese comes from the embedded .qm file.
// Switching at run time installs the new translator, and every widget retranslates itself on the
// QEvent::LanguageChange that Qt then sends.
#include <QObject>
#include <QString>
#include <QTranslator>

namespace kp::ui {

class Language : public QObject {
  Q_OBJECT
public:
  explicit Language(QObject* parent = nullptr);
  // "en" or "ja"; anything else falls back to English. Returns false if the catalogue is missing.
  bool set(const QString& code);
  QString current() const { return current_; }
  // The language of the system locale, when we have it; otherwise English.
  static QString system_default();

private:
  QTranslator translator_;
  QTranslator qt_translator_;  // Qt's own strings (standard buttons, file dialogs), when installed
  QString current_ = QStringLiteral("en");
};

}  // namespace kp::ui
