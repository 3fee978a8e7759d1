#include "workspace/body_mapping_dialog.h"

#include <algorithm>

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "motion/body_mapping_suggestion.h"
#include "motion/rule_inputs.h"
#include "skeleton/skeleton_view.h"

namespace kp::ui {

namespace {

QString landmark_text(Landmark l) {
  switch (l) {
    case Landmark::LeftHand:
      return BodyMappingDialog::tr("Left hand");
    case Landmark::RightHand:
      return BodyMappingDialog::tr("Right hand");
    case Landmark::LeftFoot:
      return BodyMappingDialog::tr("Left foot");
    case Landmark::RightFoot:
      return BodyMappingDialog::tr("Right foot");
    case Landmark::Waist:
      return BodyMappingDialog::tr("Waist");
    case Landmark::LeftShoulder:
      return BodyMappingDialog::tr("Left shoulder");
    case Landmark::RightShoulder:
      return BodyMappingDialog::tr("Right shoulder");
    case Landmark::Head:
      return BodyMappingDialog::tr("Head");
    default:
      return QString::fromLatin1(landmark_key(l).data(), int(landmark_key(l).size()));
  }
}

QString subject_text(const CaptureSubject& s) {
  return s.prefix.empty()
             ? BodyMappingDialog::tr("Labels without a prefix (%1 markers)").arg(s.points.size())
             : BodyMappingDialog::tr("%1 (%2 markers)")
                   .arg(QString::fromStdString(s.prefix))
                   .arg(s.points.size());
}

}  // namespace

BodyMappingDialog::BodyMappingDialog(std::shared_ptr<const MotionClip> clip,
                                     const std::optional<BodyMapping>& current, QWidget* parent)
    : QDialog(parent),
      clip_(std::move(clip)),
      subjects_(new QComboBox(this)),
      landmarks_(new QListWidget(this)),
      markers_(new QListWidget(this)),
      view_(new SkeletonView(this)),
      validation_(new QLabel(this)) {
  setWindowTitle(tr("Body mapping"));
  subjects_->setAccessibleName(tr("Subject"));
  subjects_->setToolTip(tr("The person to analyse; other subjects and objects are ignored"));
  landmarks_->setAccessibleName(tr("Landmarks"));
  markers_->setAccessibleName(tr("Markers of the landmark"));
  markers_->setToolTip(tr("Tick one marker, or several whose centre is the landmark"));
  validation_->setWordWrap(true);
  validation_->setAccessibleName(tr("What is still missing"));
  if (clip_)
    for (const CaptureSubject& s : capture_subjects(*clip_))
      subjects_->addItem(subject_text(s), QString::fromStdString(s.prefix));
  for (int l = 0; l < kRequiredLandmarkCount; ++l) {
    auto* item = new QListWidgetItem(landmark_text(Landmark(l)), landmarks_);
    item->setData(Qt::UserRole, l);
  }

  auto* suggest = new QPushButton(tr("Suggest"), this);
  suggest->setToolTip(tr("Fill in what the marker names and the body's geometry suggest"));
  auto* load = new QPushButton(tr("Load…"), this);
  auto* save = new QPushButton(tr("Save…"), this);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  buttons->addButton(suggest, QDialogButtonBox::ResetRole);
  buttons->addButton(load, QDialogButtonBox::ActionRole);
  buttons->addButton(save, QDialogButtonBox::ActionRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(suggest, &QPushButton::clicked, this, &BodyMappingDialog::suggest);
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a body mapping"), {},
                                                      tr("Body mappings (*.json)"));
    if (!path.isEmpty()) loadFrom(path);
  });
  connect(save, &QPushButton::clicked, this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save the body mapping"), {},
                                                tr("Body mappings (*.json)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) path += ".json";
    saveTo(path);
  });

  auto* lists = new QVBoxLayout;
  lists->addWidget(new QLabel(tr("Subject:"), this));
  lists->addWidget(subjects_);
  auto* pick = new QHBoxLayout;
  // A landmark's line lists its markers ("Left foot: LHEE + LTOE + ..."): it wraps, never scrolls.
  landmarks_->setWordWrap(true);
  landmarks_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  pick->addWidget(landmarks_, 3);
  pick->addWidget(markers_, 2);
  lists->addLayout(pick, 1);
  lists->addWidget(validation_);
  auto* row = new QHBoxLayout;
  row->addLayout(lists, 1);
  row->addWidget(view_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row, 1);
  layout->addWidget(buttons);
  resize(980, 560);

  if (clip_) view_->setClip(clip_, BodyModel());
  if (view_->labelsAction()) view_->labelsAction()->setChecked(true);
  connect(subjects_, &QComboBox::currentIndexChanged, this, &BodyMappingDialog::subjectChosen);
  connect(landmarks_, &QListWidget::currentRowChanged, this, &BodyMappingDialog::showLandmark);
  connect(markers_, &QListWidget::itemChanged, this, &BodyMappingDialog::markerToggled);
  if (current && !current->empty())
    setMapping(*current);
  else
    this->suggest();
  landmarks_->setCurrentRow(0);
}

Landmark BodyMappingDialog::currentLandmark() const {
  const QListWidgetItem* item = landmarks_->currentItem();
  return item ? Landmark(item->data(Qt::UserRole).toInt()) : Landmark::LeftHand;
}

void BodyMappingDialog::setMapping(const BodyMapping& mapping) {
  mapping_ = mapping;
  filling_ = true;
  const int subject = subjects_->findData(QString::fromStdString(mapping.subject));
  if (subject >= 0) subjects_->setCurrentIndex(subject);
  filling_ = false;
  fillMarkers();
  validate();
}

void BodyMappingDialog::suggest() {
  if (!clip_) return;
  const std::string subject = subjects_->currentData().toString().toStdString();
  const bool chosen = subjects_->count() > 1 && !mapping_.empty();
  setMapping(suggest_body_mapping(*clip_, chosen ? &subject : nullptr).mapping);
}

void BodyMappingDialog::subjectChosen() {
  if (filling_) return;
  // Another subject: its own suggestion (labels differ between subjects and objects).
  const std::string subject = subjects_->currentData().toString().toStdString();
  if (clip_) setMapping(suggest_body_mapping(*clip_, &subject).mapping);
}

void BodyMappingDialog::fillMarkers() {
  filling_ = true;
  markers_->clear();
  if (clip_) {
    const std::string subject = subjects_->currentData().toString().toStdString();
    const std::vector<std::string>& chosen = mapping_.labels[std::size_t(currentLandmark())];
    for (int p = 0; p < clip_->point_count(); ++p) {
      const std::string& name = clip_->point_names[std::size_t(p)];
      if (subject_of_label(name) != subject) continue;
      const std::string label = label_without_subject(name);
      if (label.empty()) continue;
      auto* item = new QListWidgetItem(QString::fromStdString(label), markers_);
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setData(Qt::UserRole, p);
      const bool on = std::find(chosen.begin(), chosen.end(), label) != chosen.end();
      item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
  }
  filling_ = false;
  showLandmark();
}

void BodyMappingDialog::showLandmark() {
  if (filling_) return;
  // The markers list follows the landmark chosen; rings in the 3D view round its markers.
  const std::vector<std::string>& chosen = mapping_.labels[std::size_t(currentLandmark())];
  std::vector<int> ring;
  filling_ = true;
  for (int i = 0; i < markers_->count(); ++i) {
    QListWidgetItem* item = markers_->item(i);
    const bool on =
        std::find(chosen.begin(), chosen.end(), item->text().toStdString()) != chosen.end();
    item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    if (on) ring.push_back(item->data(Qt::UserRole).toInt());
  }
  filling_ = false;
  view_->setHighlighted(ring);
}

void BodyMappingDialog::markerToggled() {
  if (filling_) return;
  std::vector<std::string>& chosen = mapping_.labels[std::size_t(currentLandmark())];
  chosen.clear();
  std::vector<int> ring;
  for (int i = 0; i < markers_->count(); ++i)
    if (markers_->item(i)->checkState() == Qt::Checked) {
      chosen.push_back(markers_->item(i)->text().toStdString());
      ring.push_back(markers_->item(i)->data(Qt::UserRole).toInt());
    }
  mapping_.subject = subjects_->currentData().toString().toStdString();
  view_->setHighlighted(ring);
  validate();
}

bool BodyMappingDialog::canAccept() const {
  if (!clip_) return false;
  try {
    body_for_analysis(*clip_, &mapping_);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void BodyMappingDialog::validate() {
  for (int i = 0; i < landmarks_->count(); ++i) {
    QListWidgetItem* item = landmarks_->item(i);
    const Landmark l = Landmark(item->data(Qt::UserRole).toInt());
    const auto& labels = mapping_.labels[std::size_t(l)];
    QStringList names;
    for (const std::string& n : labels) names << QString::fromStdString(n);
    item->setText(labels.empty()
                      ? tr("%1: not mapped").arg(landmark_text(l))
                      : tr("%1: %2").arg(landmark_text(l), names.join(QStringLiteral(" + "))));
    item->setToolTip(item->text());
  }
  QString text;
  if (clip_) {
    try {
      const BodyModel body = body_for_analysis(*clip_, &mapping_);
      const std::string missing = missing_rule_inputs_text(missing_rule_inputs(body));
      text = missing.empty() ? tr("Every landmark is mapped: the whole method can run.")
                             : tr("Partial body: these speed curves cannot be measured: %1")
                                   .arg(QString::fromStdString(missing));
    } catch (const std::exception& e) {
      text = tr("Not enough to analyse: %1").arg(QString::fromStdString(e.what()));
    }
  }
  validation_->setText(text);
  if (ok_) ok_->setEnabled(canAccept());
}

QString BodyMappingDialog::validationText() const {
  return validation_->text();
}

bool BodyMappingDialog::saveTo(const QString& path) {
  try {
    write_body_mapping(path.toStdString(), mapping_);
    return true;
  } catch (const std::exception& e) {
    validation_->setText(
        tr("The mapping cannot be saved: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool BodyMappingDialog::loadFrom(const QString& path) {
  try {
    setMapping(read_body_mapping(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    validation_->setText(
        tr("The mapping cannot be loaded: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

}  // namespace kp::ui
