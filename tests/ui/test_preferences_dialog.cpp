// The preferences switch the language of open windows at once and scale the interface text, and
// Japanese text is drawn with Japanese glyphs, not missing-glyph boxes.
#include <QApplication>
#include <QComboBox>
#include <QFontDatabase>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QSpinBox>
#include <QtTest>

#include "language.h"
#include "preferences_dialog.h"

namespace {

QImage draw(const QFont& font, const QString& text) {
  QImage image(160, 64, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  QFont big = font;
  big.setPointSize(28);
  painter.setFont(big);
  painter.setPen(Qt::black);
  painter.drawText(image.rect(), Qt::AlignCenter, text);
  return image;
}

int ink(const QImage& image) {
  int dark = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) dark += qGray(image.pixel(x, y)) < 128;
  return dark;
}

}  // namespace

class PreferencesDialogTest : public QObject {
  Q_OBJECT
private slots:
  void cleanup() { kp::ui::apply_interface_font(100, QStringLiteral("en")); }

  void languageSwitchesAtOnce() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("en")));
    kp::ui::PreferencesDialog dialog(language);
    dialog.show();
    QCOMPARE(dialog.windowTitle(), QStringLiteral("Preferences"));
    QComboBox* box = dialog.language_box();
    QCOMPARE(box->currentData().toString(), QStringLiteral("en"));
    box->setCurrentIndex(box->findData(QStringLiteral("ja")));
    QCOMPARE(language.current(), QStringLiteral("ja"));
    QTRY_COMPARE(dialog.windowTitle(), QStringLiteral("環境設定"));
    QVERIFY(QApplication::font().families().contains(QStringLiteral("Noto Sans CJK JP")));
    box->setCurrentIndex(box->findData(QStringLiteral("en")));
    QCOMPARE(language.current(), QStringLiteral("en"));
    QTRY_COMPARE(dialog.windowTitle(), QStringLiteral("Preferences"));
    QVERIFY(!QApplication::font().families().contains(QStringLiteral("Noto Sans CJK JP")));
  }

  void dialogStartsOnTheCurrentLanguage() {
    kp::ui::Language language;
    QVERIFY(language.set(QStringLiteral("ja")));
    kp::ui::PreferencesDialog dialog(language);
    QCOMPARE(dialog.language_box()->currentData().toString(), QStringLiteral("ja"));
    QCOMPARE(dialog.windowTitle(), QStringLiteral("環境設定"));
    QVERIFY(language.set(QStringLiteral("en")));
  }

  void textScales() {
    kp::ui::Language language;
    kp::ui::PreferencesDialog dialog(language);
    QLabel label(QStringLiteral("Tempo"));  // a widget that existed before the change
    const double base = QFontDatabase::systemFont(QFontDatabase::GeneralFont).pointSizeF();
    QVERIFY(base > 0);
    QCOMPARE(dialog.font_scale_box()->value(), 100);
    dialog.font_scale_box()->setValue(150);
    QCOMPARE(kp::ui::interface_font_percent(), 150);
    QVERIFY(qAbs(QApplication::font().pointSizeF() - 1.5 * base) < 0.01);
    QTRY_VERIFY(qAbs(label.font().pointSizeF() - 1.5 * base) < 0.01);  // Qt posts the change
    dialog.font_scale_box()->setValue(20);  // below the range: clamped, never unreadable
    QCOMPARE(dialog.font_scale_box()->value(), 50);
    QCOMPARE(kp::ui::interface_font_percent(), 50);
    kp::ui::PreferencesDialog reopened(language);
    QCOMPARE(reopened.font_scale_box()->value(), 50);
  }

  // Kana and kanji need a font that has them; distinct characters must not draw the same box.
  void japaneseTextHasGlyphs() {
    const QFont font = kp::ui::interface_font(100, QStringLiteral("ja"));
    const QImage stop = draw(font, QStringLiteral("止"));
    const QImage beat = draw(font, QStringLiteral("拍"));
    const QImage kana = draw(font, QStringLiteral("と"));
    QVERIFY(ink(stop) > 30 && ink(beat) > 30 && ink(kana) > 30);
    QVERIFY(stop != beat && beat != kana && stop != kana);
    // Where the Japanese and Chinese Noto fonts are both installed, 直 differs between them, and
    // the interface must draw the Japanese form.
    if (QFontDatabase::hasFamily(QStringLiteral("Noto Sans CJK JP")) &&
        QFontDatabase::hasFamily(QStringLiteral("Noto Sans CJK SC"))) {
      const QImage ours = draw(font, QStringLiteral("直"));
      QCOMPARE(ours, draw(QFont(QStringLiteral("Noto Sans CJK JP")), QStringLiteral("直")));
      QVERIFY(ours != draw(QFont(QStringLiteral("Noto Sans CJK SC")), QStringLiteral("直")));
    }
  }
};

QTEST_MAIN(PreferencesDialogTest)
#include "test_preferences_dialog.moc"
