// The Japanese catalogue is complete and correct, and it is the one the program loads.
// translations/keypose_ja.ts (refreshed by lupdate at every build) must have no unfinished,
// vanished or obsolete entry, no empty translation, the same placeholders (%1, %n...) as its
// source, and an accelerator wherever the source has one. The checker is first tried on small
// documents with known faults, so that a checker which finds nothing cannot pass unnoticed.
#include <QApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTreeWidget>
#include <QXmlStreamReader>
#include <QtTest>

#include "analysis/parameters.h"
#include "key_reference_dialog.h"
#include "language.h"
#include "parameter_spec_texts.h"
#include "preferences_dialog.h"

namespace {

struct Message {
  QString context, source, comment, type;
  QStringList translations;  // one, or one per plural form
  bool numerus = false;
};

struct Catalogue {
  QList<Message> messages;
  QString error;  // XML error, empty when the file parsed
};

Catalogue parse_ts(const QString& xml) {
  Catalogue catalogue;
  QXmlStreamReader reader(xml);
  QString context;
  Message message;
  while (!reader.atEnd()) {
    reader.readNext();
    if (!reader.isStartElement()) {
      if (reader.isEndElement() && reader.name() == u"message") catalogue.messages << message;
      continue;
    }
    const auto name = reader.name();
    if (name == u"name") {
      context = reader.readElementText();
    } else if (name == u"message") {
      message = Message{
          context, {}, {}, {}, {}, reader.attributes().value(QStringLiteral("numerus")) == u"yes"};
    } else if (name == u"source") {
      message.source = reader.readElementText();
    } else if (name == u"comment") {
      message.comment = reader.readElementText();
    } else if (name == u"translation") {
      message.type = reader.attributes().value(QStringLiteral("type")).toString();
      if (!message.numerus) message.translations << reader.readElementText();
    } else if (name == u"numerusform") {
      message.translations << reader.readElementText();
    }
  }
  if (reader.hasError())
    catalogue.error =
        QStringLiteral("line %1: %2").arg(reader.lineNumber()).arg(reader.errorString());
  return catalogue;
}

QSet<QString> placeholders(const QString& text) {
  static const QRegularExpression pattern(QStringLiteral("%L?(\\d+|n)"));
  QSet<QString> found;
  for (const auto& match : pattern.globalMatch(text)) found.insert(match.captured(0));
  return found;
}

// A single '&' marks an accelerator; "&&" is a literal ampersand.
bool has_accelerator(const QString& text) {
  static const QRegularExpression pattern(QStringLiteral("&\\S"));
  return pattern.match(QString(text).remove(QStringLiteral("&&"))).hasMatch();
}

QStringList problems(const Catalogue& catalogue) {
  QStringList found;
  if (!catalogue.error.isEmpty()) found << QStringLiteral("XML error ") + catalogue.error;
  for (const Message& m : catalogue.messages) {
    const QString where = m.context + QStringLiteral(": \"") + m.source + u'"';
    // tr() looks messages up under the class's full name; a context without the namespace is
    // one lupdate could not resolve (a header it did not find), and never matches at run time.
    if (!m.context.startsWith(QLatin1String("kp::")))
      found << where + QStringLiteral(" has a context outside namespace kp");
    if (!m.type.isEmpty()) {
      found << where + QStringLiteral(" is ") + m.type;
      continue;
    }
    if (m.translations.isEmpty()) found << where + QStringLiteral(" has no translation");
    for (const QString& t : m.translations) {
      if (t.trimmed().isEmpty()) found << where + QStringLiteral(" has an empty translation");
      if (!t.trimmed().isEmpty() && placeholders(t) != placeholders(m.source))
        found << where + QStringLiteral(" has other placeholders: \"") + t + u'"';
      if (has_accelerator(m.source) && !has_accelerator(t))
        found << where + QStringLiteral(" lost its accelerator: \"") + t + u'"';
    }
  }
  return found;
}

QString ts_document(const QString& messages) {
  return QStringLiteral(
             "<?xml version=\"1.0\" encoding=\"utf-8\"?><!DOCTYPE TS>"
             "<TS version=\"2.1\" language=\"ja_JP\"><context><name>kp::C</name>") +
         messages + QStringLiteral("</context></TS>");
}

QString read_text(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

const QString kTsPath = QStringLiteral(KP_SOURCE_DIR "/translations/keypose_ja.ts");

}  // namespace

class TranslationsTest : public QObject {
  Q_OBJECT
private slots:
  void checkerFindsEachKindOfFault() {
    const auto faults = [](const QString& message) {
      return problems(parse_ts(ts_document(message))).size();
    };
    QCOMPARE(faults("<message><source>Play</source><translation>再生</translation></message>"), 0);
    QCOMPARE(faults("<message><source>Play</source><translation type=\"unfinished\"></translation>"
                    "</message>"),
             1);
    QCOMPARE(faults("<message><source>Play</source><translation type=\"unfinished\">再生"
                    "</translation></message>"),
             1);
    QCOMPARE(faults("<message><source>Old</source><translation type=\"vanished\">古い"
                    "</translation></message>"),
             1);
    QCOMPARE(faults("<message><source>Old</source><translation type=\"obsolete\">古い"
                    "</translation></message>"),
             1);
    QCOMPARE(faults("<message><source>%1 of %2</source><translation>%1</translation></message>"),
             1);
    QCOMPARE(faults("<message><source>&amp;Open</source><translation>開く</translation></message>"),
             1);
    QCOMPARE(faults("<message><source>&amp;Open</source><translation>開く(&amp;O)</translation>"
                    "</message>"),
             0);
    QCOMPARE(faults("<message><source>R&amp;&amp;D</source><translation>研究開発</translation>"
                    "</message>"),
             0);
    QCOMPARE(faults("<message numerus=\"yes\"><source>%n key poses</source><translation>"
                    "<numerusform></numerusform></translation></message>"),
             1);
    QCOMPARE(faults("<message numerus=\"yes\"><source>%n key poses</source><translation>"
                    "<numerusform>%n 個のキーポーズ</numerusform></translation></message>"),
             0);
    QCOMPARE(faults("<message><source>Play</source>"), 1);  // broken XML
    QCOMPARE(problems(parse_ts(QStringLiteral(
                          "<TS><context><name>SpeedLane</name><message><source>Speed</source>"
                          "<translation>速さ</translation></message></context></TS>")))
                 .size(),
             1);
  }

  void japaneseCatalogueIsComplete() {
    const QString xml = read_text(kTsPath);
    QVERIFY2(!xml.isEmpty(), qPrintable(kTsPath + " cannot be read"));
    const Catalogue catalogue = parse_ts(xml);
    QVERIFY(catalogue.messages.size() > 10);
    const QStringList found = problems(catalogue);
    QVERIFY2(found.isEmpty(), qPrintable(QStringLiteral("%1 problem(s) in keypose_ja.ts:\n  %2")
                                             .arg(found.size())
                                             .arg(found.join(QStringLiteral("\n  ")))));
  }

  // The embedded .qm is built from the .ts: every finished entry translates to what the .ts says.
  void embeddedCatalogueMatchesTheTsFile() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("ja")));
    QCOMPARE(language.current(), QStringLiteral("ja"));
    int checked = 0;
    for (const Message& m : parse_ts(read_text(kTsPath)).messages) {
      if (!m.type.isEmpty() || m.translations.isEmpty()) continue;
      const QByteArray context = m.context.toUtf8(), source = m.source.toUtf8(),
                       comment = m.comment.toUtf8();
      const char* disambiguation = m.comment.isEmpty() ? nullptr : comment.constData();
      QString expected = m.translations.first();
      QString got;
      if (m.numerus) {
        got = QCoreApplication::translate(context, source, disambiguation, 3);
        expected.replace(QStringLiteral("%n"), QStringLiteral("3"));
      } else {
        got = QCoreApplication::translate(context, source, disambiguation);
      }
      QVERIFY2(got == expected, qPrintable(m.context + ": " + m.source + " -> " + got));
      ++checked;
    }
    QVERIFY(checked > 10);
    QVERIFY(language.set(QStringLiteral("en")));
    QCOMPARE(QCoreApplication::translate("kp::ui::KeyReferenceDialog", "Keys and Mouse"),
             QStringLiteral("Keys and Mouse"));
  }

  // A window already open changes language when the language is switched: no restart.
  void openWindowsRetranslateAtOnce() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("en")));
    QWidget owner;
    kp::ui::KeyReferenceDialog reference(&owner);
    kp::ui::PreferencesDialog preferences(language);
    reference.show();
    preferences.show();
    QCOMPARE(reference.windowTitle(), QStringLiteral("Keys and Mouse"));
    QVERIFY(language.set(QStringLiteral("ja")));
    QTRY_COMPARE(reference.windowTitle(), QStringLiteral("キーとマウス"));
    QCOMPARE(preferences.windowTitle(), QStringLiteral("環境設定"));
    QCOMPARE(reference.tree()->headerItem()->text(0), QStringLiteral("操作"));
    QVERIFY(language.set(QStringLiteral("en")));
    QTRY_COMPARE(reference.windowTitle(), QStringLiteral("Keys and Mouse"));
    QCOMPARE(preferences.windowTitle(), QStringLiteral("Preferences"));
  }

  // Qt's own buttons speak Japanese too (package qt6-translations-l10n, installed by
  // scripts/dependencies.sh), and go back to English with the rest.
  void standardButtonsFollowTheLanguage() {
    kp::ui::Language language;
    QDialogButtonBox buttons(QDialogButtonBox::Close);
    QVERIFY(language.set(QStringLiteral("ja")));
    QTRY_VERIFY(buttons.button(QDialogButtonBox::Close)->text().contains(QStringLiteral("閉じる")));
    QVERIFY(language.set(QStringLiteral("en")));
    QTRY_VERIFY(buttons.button(QDialogButtonBox::Close)->text().contains(QStringLiteral("Close")));
  }

  // The thresholds' labels and descriptions come from core (no Qt, so no lupdate there): each one
  // must be marked in ui/parameter_spec_texts.cpp and translated.
  void everyThresholdIsTranslated() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("ja")));
    QStringList untranslated;
    for (const kp::ParameterSpec& spec : kp::parameter_specs())
      for (const std::string& text : {spec.label, spec.description})
        if (kp::ui::translated_parameter_text(text) == QString::fromStdString(text))
          untranslated << QString::fromStdString(spec.key + ": " + text);
    QVERIFY(kp::parameter_specs().size() > 10);
    QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(QStringLiteral("\n  "))));
    QVERIFY(language.set(QStringLiteral("en")));
  }

  void unknownLanguageFallsBackToEnglish() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("ja")));
    QVERIFY(language.set(QStringLiteral("xx")));
    QCOMPARE(language.current(), QStringLiteral("en"));
    QCOMPARE(QCoreApplication::translate("kp::ui::PreferencesDialog", "Preferences"),
             QStringLiteral("Preferences"));
  }
};

QTEST_MAIN(TranslationsTest)
#include "test_translations.moc"
