#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>

// Resources compiled into a static library must be registered explicitly.
static void register_ui_resources() {
  Q_INIT_RESOURCE(translations);
  Q_INIT_RESOURCE(resources);
}

namespace kp::ui {

Language::Language(QObject* parent) : QObject(parent) {
  register_ui_resources();
}

bool Language::set(const QString& code) {
  QCoreApplication::removeTranslator(&translator_);
  QCoreApplication::removeTranslator(&qt_translator_);
  current_ = QStringLiteral("en");
  if (code != QLatin1String("ja")) return true;
  if (!translator_.load(QStringLiteral(":/i18n/keypose_ja.qm"))) return false;
  // Qt's catalogue (package qt6-translations-l10n) is optional: without it only Qt's own
  // buttons stay in English.
  if (qt_translator_.load(QStringLiteral("qtbase_ja"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(&qt_translator_);
  QCoreApplication::installTranslator(&translator_);
  current_ = code;
  return true;
}

QString Language::system_default() {
  return QLocale::system().language() == QLocale::Japanese ? QStringLiteral("ja")
                                                           : QStringLiteral("en");
}

}  // namespace kp::ui
