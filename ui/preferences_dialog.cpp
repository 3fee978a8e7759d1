#include "preferences_dialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "interface_preferences.h"
#include "language.h"

namespace kp::ui {
namespace {

constexpr int kMinPercent = InterfacePreferences::kMinTextPercent;
constexpr int kMaxPercent = InterfacePreferences::kMaxTextPercent;

// Fonts that draw kana and kanji with Japanese glyph shapes, most common on Linux first; missing
// ones are skipped by Qt. The install step brings Noto Sans CJK.
QStringList japanese_fallbacks() {
  return {QStringLiteral("Noto Sans CJK JP"), QStringLiteral("Noto Sans JP"),
          QStringLiteral("IPAexGothic"), QStringLiteral("IPAGothic"),
          QStringLiteral("TakaoPGothic")};
}

double size_of(const QFont& font) {
  return font.pointSizeF() > 0 ? font.pointSizeF() : font.pixelSize();
}

}  // namespace

QFont interface_font(int percent, const QString& language) {
  percent = std::clamp(percent, kMinPercent, kMaxPercent);
  QFont font = QFontDatabase::systemFont(QFontDatabase::GeneralFont);
  if (font.pointSizeF() > 0)
    font.setPointSizeF(font.pointSizeF() * percent / 100.0);
  else
    font.setPixelSize(
        std::max(1, static_cast<int>(std::lround(font.pixelSize() * percent / 100.0))));
  QStringList families{font.family()};
  if (language == QLatin1String("ja")) families += japanese_fallbacks();
  font.setFamilies(families);
  return font;
}

void apply_interface_font(int percent, const QString& language) {
  QApplication::setFont(interface_font(percent, language));
}

int interface_font_percent() {
  const double base = size_of(QFontDatabase::systemFont(QFontDatabase::GeneralFont));
  if (base <= 0) return 100;
  return static_cast<int>(std::lround(100.0 * size_of(QApplication::font()) / base));
}

PreferencesDialog::PreferencesDialog(Language& language, QWidget* parent,
                                     InterfacePreferences* remember)
    : QDialog(parent), language_(language), remember_(remember) {
  language_label_ = new QLabel(this);
  language_box_ = new QComboBox(this);
  // Each language is named in itself, never translated: someone who cannot read the current
  // language must still find their own.
  language_box_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_box_->addItem(QStringLiteral("日本語"), QStringLiteral("ja"));
  language_box_->setCurrentIndex(std::max(0, language_box_->findData(language_.current())));
  language_label_->setBuddy(language_box_);

  font_label_ = new QLabel(this);
  font_scale_ = new QSpinBox(this);
  font_scale_->setRange(kMinPercent, kMaxPercent);
  font_scale_->setSingleStep(10);
  font_scale_->setValue(std::clamp(interface_font_percent(), kMinPercent, kMaxPercent));
  font_label_->setBuddy(font_scale_);

  auto* form = new QFormLayout;
  form->addRow(language_label_, language_box_);
  form->addRow(font_label_, font_scale_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addStretch(1);
  layout->addWidget(buttons);

  connect(language_box_, &QComboBox::currentIndexChanged, this,
          &PreferencesDialog::choose_language);
  connect(font_scale_, &QSpinBox::valueChanged, this, &PreferencesDialog::choose_font_scale);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  retranslate();
}

void PreferencesDialog::choose_language(int index) {
  const QString code = language_box_->itemData(index).toString();
  if (!language_.set(code)) {
    // The catalogue is missing: stay in the language that works, and show that.
    const QSignalBlocker blocker(language_box_);
    language_box_->setCurrentIndex(std::max(0, language_box_->findData(language_.current())));
  }
  apply_interface_font(font_scale_->value(), language_.current());
  if (remember_) remember_->setLanguage(language_.current());
}

void PreferencesDialog::choose_font_scale(int percent) {
  apply_interface_font(percent, language_.current());
  if (remember_) remember_->setTextPercent(percent);
}

void PreferencesDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
  // A larger text size chosen here: the dialog grows with it (its controls are never clipped).
  if (event->type() == QEvent::FontChange || event->type() == QEvent::LanguageChange)
    resize(sizeHint().expandedTo(size()));
}

void PreferencesDialog::retranslate() {
  setWindowTitle(tr("Preferences"));
  language_label_->setText(tr("Interface &language:"));
  language_box_->setToolTip(tr("The language of menus, labels and messages. It changes at once."));
  font_label_->setText(tr("Text &size:"));
  //: Suffix of the text size, in percent of the system's normal size.
  font_scale_->setSuffix(tr(" %"));
  font_scale_->setToolTip(
      tr("Size of all interface text, in percent of the system's normal size."));
}

}  // namespace kp::ui
