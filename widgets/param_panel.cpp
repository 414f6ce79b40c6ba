#include "widgets/param_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/params/param_table.h"

namespace lintel {

namespace {

// A slider whose drag moves a tenth as fast with Shift held: a 150 px slider over 255 steps
// otherwise cannot set one value in its range (a 1 px move is nearly 2 steps). A press beside
// the handle puts the handle there and drags it from there, so that press and release are one
// change (one undo step), not a page step repeated for as long as the button is held.
class FineSlider : public QSlider {
 public:
  using QSlider::QSlider;

 protected:
  void mousePressEvent(QMouseEvent* e) override {
    press_x_ = e->position().x();
    press_value_ = value();
    if (e->button() == Qt::LeftButton && !Handle().contains(e->position().toPoint())) {
      jumped_ = true;
      setSliderDown(true);  // sliderPressed: the change starts here
      setSliderPosition(ValueAt(e->position().x()));
      press_value_ = sliderPosition();
      e->accept();
      return;
    }
    QSlider::mousePressEvent(e);
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (jumped_ && !(e->modifiers() & Qt::ShiftModifier)) {
      setSliderPosition(ValueAt(e->position().x()));
      e->accept();
      return;
    }
    if (!(e->modifiers() & Qt::ShiftModifier) || !isSliderDown() || width() <= 0) {
      QSlider::mouseMoveEvent(e);
      return;
    }
    const double per_px = double(maximum() - minimum()) / width();
    setSliderPosition(press_value_ +
                      int(std::lround((e->position().x() - press_x_) * per_px / 10)));
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (jumped_) {
      jumped_ = false;
      setSliderDown(false);  // sliderReleased: the whole press is committed once
      e->accept();
      return;
    }
    QSlider::mouseReleaseEvent(e);
  }

 private:
  QRect Handle() const {
    QStyleOptionSlider o;
    initStyleOption(&o);
    return style()->subControlRect(QStyle::CC_Slider, &o, QStyle::SC_SliderHandle, this);
  }
  // The value whose handle centre is at x (px in this widget).
  int ValueAt(double x) const {
    QStyleOptionSlider o;
    initStyleOption(&o);
    const QRect groove =
        style()->subControlRect(QStyle::CC_Slider, &o, QStyle::SC_SliderGroove, this);
    const QRect handle = Handle();
    const int span = std::max(1, groove.width() - handle.width());
    const int at = int(std::lround(x)) - groove.x() - handle.width() / 2;
    return QStyle::sliderValueFromPosition(minimum(), maximum(), std::clamp(at, 0, span), span,
                                           o.upsideDown);
  }
  double press_x_ = 0;
  int press_value_ = 0;
  bool jumped_ = false;  // pressed beside the handle: this class drags it
};

QString Unit(const ParamSpec& spec) {
  return QString::fromUtf8(spec.unit.data(), qsizetype(spec.unit.size()));
}

}  // namespace

struct ParamPanel::Row {
  const ParamSpec* spec = nullptr;
  QLabel* name = nullptr;
  QSlider* slider = nullptr;
  QDoubleSpinBox* spin = nullptr;
  QCheckBox* check = nullptr;
  QComboBox* combo = nullptr;
  QToolButton* reset = nullptr;
  QWidget* field = nullptr;
  QGroupBox* group = nullptr;
  QString haystack;  // key, name and help, lower case, for the search box
  double value = 0;
  double drag_start = 0;  // value when the slider was pressed
  int ToSlider(double v) const { return int(std::lround((v - spec->min) / spec->step)); }
  double FromSlider(int i) const { return spec->min + i * spec->step; }
};

ParamPanel::ParamPanel(QWidget* parent) : QWidget(parent) { Build(); }

void ParamPanel::Build() {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);
  auto* top = new QHBoxLayout();
  presets_ = new QComboBox(this);
  presets_->setObjectName("presets");
  presets_->setToolTip("Load a preset: the built-in default and thesis, or one you saved");
  presets_->addItems({"default", "thesis"});
  auto* save = new QPushButton("Save preset...", this);
  auto* reset_all = new QPushButton("Reset all", this);
  reset_all->setObjectName("reset-all");
  reset_all->setToolTip("Every parameter back to the default preset");
  top->addWidget(new QLabel("Preset", this));
  top->addWidget(presets_, 1);
  top->addWidget(save);
  top->addWidget(reset_all);
  outer->addLayout(top);
  auto* filter_row = new QHBoxLayout();
  search_ = new QLineEdit(this);
  search_->setObjectName("param-search");
  search_->setPlaceholderText("Search parameters (name, key or help)");
  search_->setClearButtonEnabled(true);
  changed_only_ = new QCheckBox("Changed only", this);
  changed_only_->setObjectName("changed-only");
  changed_only_->setToolTip("Show only the parameters that differ from the default preset");
  filter_row->addWidget(search_, 1);
  filter_row->addWidget(changed_only_);
  outer->addLayout(filter_row);
  connect(search_, &QLineEdit::textChanged, this, &ParamPanel::Filter);
  connect(changed_only_, &QCheckBox::toggled, this, &ParamPanel::Filter);
  connect(presets_, &QComboBox::activated, this,
          [this](int i) { emit presetRequested(presets_->itemText(i)); });
  connect(save, &QPushButton::clicked, this, &ParamPanel::savePresetRequested);
  connect(reset_all, &QPushButton::clicked, this, &ParamPanel::resetAllRequested);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* inner = new QWidget(scroll);
  auto* groups = new QVBoxLayout(inner);
  QString group;
  QFormLayout* form = nullptr;
  QGroupBox* box = nullptr;
  // One label column wide enough for the longest name in bold with its "changed" dot, so a
  // changed parameter never shifts the sliders.
  QFont bold = font();
  bold.setBold(true);
  int label_width = 0;
  for (const ParamSpec& spec : ParamTable()) {
    const QString key = QString::fromUtf8(spec.key.data(), qsizetype(spec.key.size()));
    label_width =
        std::max(label_width,
                 QFontMetrics(bold).horizontalAdvance("\u25CF " + key.mid(key.indexOf('.') + 1)));
  }
  for (const ParamSpec& spec : ParamTable()) {
    const QString g = QString::fromUtf8(spec.Group().data(), qsizetype(spec.Group().size()));
    if (g != group) {
      group = g;
      box = new QGroupBox(g, inner);
      form = new QFormLayout(box);
      form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
      groups->addWidget(box);
    }
    auto* row = new Row;
    row->spec = &spec;
    const QString key = QString::fromUtf8(spec.key.data(), qsizetype(spec.key.size()));
    rows_.insert(key, row);
    const QString name = key.mid(key.indexOf('.') + 1);
    row->name = new QLabel(name, inner);
    row->name->setFixedWidth(label_width + 4);
    row->group = box;
    QString tip = QString::fromUtf8(spec.help.data(), qsizetype(spec.help.size())) + "\n\n" + key +
                  "\ndefault " + QString::fromStdString(spec.Format(spec.default_value)) +
                  ", thesis " + QString::fromStdString(spec.Format(spec.thesis_value));
    if (spec.type == ParamType::kInt || spec.type == ParamType::kDouble)
      tip += QString("\nrange %1 to %2 %3").arg(spec.min).arg(spec.max).arg(Unit(spec));
    if (Unit(spec) == "px240")
      tip +=
          "\npx240: pixels of the 320x240 image the detector works on (half the camera's 640x480;"
          " 1 px240 = 2 camera pixels)";
    if (row->slider || spec.type == ParamType::kInt || spec.type == ParamType::kDouble)
      tip += "\nDrag with Shift held for fine steps";
    row->name->setToolTip(tip);
    row->haystack =
        (key + " " + name + " " + QString::fromUtf8(spec.help.data(), qsizetype(spec.help.size())))
            .toLower();
    auto* field = new QWidget(inner);
    row->field = field;
    auto* h = new QHBoxLayout(field);
    h->setContentsMargins(0, 0, 0, 0);
    if (spec.type == ParamType::kBool) {
      row->check = new QCheckBox(field);
      row->check->setObjectName("check:" + key);
      h->addWidget(row->check, 1);
      connect(row->check, &QCheckBox::toggled, this,
              [this, row](bool on) { Emit(*row, on ? 1 : 0, true); });
    } else if (spec.type == ParamType::kEnum) {
      row->combo = new QComboBox(field);
      row->combo->setObjectName("combo:" + key);
      for (const auto& e : spec.enum_names)
        row->combo->addItem(QString::fromUtf8(e.data(), qsizetype(e.size())));
      h->addWidget(row->combo, 1);
      connect(row->combo, &QComboBox::currentIndexChanged, this,
              [this, row](int i) { Emit(*row, i, true); });
    } else {
      row->slider = new FineSlider(Qt::Horizontal, field);
      row->slider->setToolTip(row->name->toolTip());
      row->slider->setObjectName("slider:" + key);
      row->slider->setRange(0, row->ToSlider(spec.max));
      row->spin = new QDoubleSpinBox(field);
      row->spin->setObjectName("spin:" + key);
      row->spin->setRange(spec.min, spec.max);
      row->spin->setSingleStep(spec.step);
      const int decimals = spec.type == ParamType::kInt
                               ? 0
                               : std::max(0, int(std::ceil(-std::log10(spec.step) - 1e-9)));
      row->spin->setDecimals(decimals);
      row->spin->setKeyboardTracking(false);
      row->spin->setSuffix(
          spec.unit.empty()
              ? QString()
              : " " + QString::fromUtf8(spec.unit.data(), qsizetype(spec.unit.size())));
      h->addWidget(row->slider, 1);
      h->addWidget(row->spin);
      connect(row->slider, &QSlider::sliderPressed, this, [row] { row->drag_start = row->value; });
      connect(row->slider, &QSlider::valueChanged, this, [this, row](int i) {
        // While dragging: live only; the release commits the whole drag as one step.
        Emit(*row, row->FromSlider(i), !row->slider->isSliderDown());
      });
      connect(row->slider, &QSlider::sliderReleased, this, [this, row] {
        if (row->value != row->drag_start)
          emit committed(QString::fromUtf8(row->spec->key.data(), qsizetype(row->spec->key.size())),
                         row->drag_start, row->value);
      });
      connect(row->spin, &QDoubleSpinBox::valueChanged, this,
              [this, row](double v) { Emit(*row, v, true); });
    }
    row->reset = new QToolButton(field);
    row->reset->setText("\u21BA");
    row->reset->setObjectName("reset:" + key);
    row->reset->setToolTip("Back to the default, " +
                           QString::fromStdString(spec.Format(spec.default_value)));
    h->addWidget(row->reset);
    connect(row->reset, &QToolButton::clicked, this,
            [this, row] { Emit(*row, row->spec->default_value, true); });
    form->addRow(row->name, field);
  }
  groups->addStretch(1);
  scroll->setWidget(inner);
  outer->addWidget(scroll, 1);
  SetParams(shown_);
}

void ParamPanel::Emit(Row& row, double value, bool final) {
  if (row.spec->type == ParamType::kInt) value = std::round(value);
  if (value == row.value) {
    return;
  }
  const double old = row.value;
  Show(row, value);
  const QString key = QString::fromUtf8(row.spec->key.data(), qsizetype(row.spec->key.size()));
  emit liveChange(key, value);
  if (final) emit committed(key, old, value);
}

void ParamPanel::Show(Row& row, double value) {
  row.value = value;
  const QSignalBlocker b1(row.slider), b2(row.spin), b3(row.check), b4(row.combo);
  if (row.slider && !row.slider->isSliderDown()) row.slider->setValue(row.ToSlider(value));
  if (row.spin) row.spin->setValue(value);
  if (row.check) row.check->setChecked(value != 0);
  if (row.combo) row.combo->setCurrentIndex(int(value));
  // Changed from the default: bold name with a dot.
  const bool changed = value != row.spec->default_value;
  QFont f = row.name->font();
  f.setBold(changed);
  row.name->setFont(f);
  const QString key = QString::fromUtf8(row.spec->key.data(), qsizetype(row.spec->key.size()));
  const QString name = key.mid(key.indexOf('.') + 1);
  row.name->setText(changed ? "\u25CF " + name : name);
  row.reset->setEnabled(changed);
  if (changed_only_ && changed_only_->isChecked()) Filter();
}

void ParamPanel::SetParams(const DetectorParams& params) {
  shown_ = params;
  for (Row* row : rows_) Show(*row, row->spec->get(params));
}

void ParamPanel::Filter() {
  const QStringList words = search_->text().toLower().split(' ', Qt::SkipEmptyParts);
  QHash<QGroupBox*, bool> any;
  for (Row* row : rows_) {
    bool show = !changed_only_->isChecked() || row->value != row->spec->default_value;
    for (const QString& w : words) show = show && row->haystack.contains(w);
    row->name->setVisible(show);
    row->field->setVisible(show);
    any[row->group] = any.value(row->group) || show;
  }
  for (auto it = any.begin(); it != any.end(); ++it) it.key()->setVisible(it.value());
}

int ParamPanel::visible_rows() const {
  int n = 0;
  for (Row* row : rows_) n += !row->field->isHidden();
  return n;
}

void ParamPanel::SelectPreset(const QString& name) {
  const int i = presets_->findText(name);
  if (i < 0) return;
  const QSignalBlocker block(presets_);
  presets_->setCurrentIndex(i);
}

void ParamPanel::SetUserPresets(const QStringList& names) {
  const QSignalBlocker block(presets_);
  while (presets_->count() > 2) presets_->removeItem(2);
  presets_->addItems(names);
}

}  // namespace lintel
