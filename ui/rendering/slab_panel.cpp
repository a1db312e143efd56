#include "ui/rendering/slab_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>

#include "ui/views/mpr_view.h"

namespace ui {

SlabPanel::SlabPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setColumnStretch(3, 1);
}

void SlabPanel::addPane(const QString& name, MprView* pane) {
  auto* layout = static_cast<QGridLayout*>(this->layout());
  const int r = static_cast<int>(rows_.size()) * 2;
  Row row{pane, new QComboBox, new QDoubleSpinBox, new QLabel};
  row.mode->addItems({"MIP", "MinIP", "Mean"});
  row.mode->setToolTip("Slab mode of the " + name + " pane (S in the pane cycles it)");
  row.thickness->setRange(0, 2000);
  row.thickness->setDecimals(1);
  row.thickness->setSingleStep(1);
  row.thickness->setSuffix(" mm");
  row.thickness->setSpecialValueText("thin");
  row.thickness->setToolTip("Slab thickness (0 = thin plane; ] and [ in the pane change it by 2 mm)");
  row.note->setStyleSheet("color: #e0a030;");
  layout->addWidget(new QLabel(name), r, 0);
  layout->addWidget(row.mode, r, 1);
  layout->addWidget(row.thickness, r, 2);
  layout->addWidget(row.note, r + 1, 0, 1, 4);
  rows_.push_back(row);
  connect(row.mode, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, row] { apply(row); });
  connect(row.thickness, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, row] { apply(row); });
  connect(pane, &MprView::slabChanged, this, [this, row] { refresh(row); });
  connect(pane, &MprView::planeChanged, this, [this, row] { refresh(row); });
  refresh(row);
}

void SlabPanel::refresh() {
  for (const Row& row : rows_) refresh(row);
}

void SlabPanel::refresh(const Row& row) {
  const QSignalBlocker a(row.mode), b(row.thickness);
  const render::Slab slab = row.pane->slab();
  row.mode->setCurrentIndex(static_cast<int>(slab.mode));
  row.thickness->setValue(slab.thicknessMm);
  row.note->setText(row.pane->slabClamped() ? QString("clamped to the volume's depth, %1 mm").arg(slab.thicknessMm, 0, 'f', 1)
                                            : QString());
  row.note->setVisible(row.pane->slabClamped());
  row.mode->setEnabled(row.pane->hasVolume());
  row.thickness->setEnabled(row.pane->hasVolume());
}

void SlabPanel::apply(const Row& row) {
  row.pane->setSlab({row.thickness->value(), static_cast<render::SlabMode>(row.mode->currentIndex())});
  refresh(row);
}

QString SlabPanel::note(int row) const { return rows_[static_cast<size_t>(row)].note->text(); }

}  // namespace ui
