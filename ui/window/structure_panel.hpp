// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure_panel.hpp
/// The structure of the controller being edited (DESIGN §3.13): a choice of PID, Reset PID,
/// PID + CgLp, PID + Clegg integrator or PID + PCI (a general reset chain from a file is shown
/// as it is), that structure's own parameters (the CgLp's phase at ω_c and ratios, the PCI's p,
/// the Reset PID's placement, the shaping filter in the reset trigger) and the block diagram of
/// the tuned chain. γ, α, the phase margin and the frequency ratios stay in the parameter panel.
/// It emits edits; the document applies them.
#include <QColor>
#include <QWidget>
#include <map>
#include <string>

#include "resetlab/study/study.hpp"
#include "window/design_edit.hpp"

class QCheckBox;
class QComboBox;
class QLabel;

namespace resetlab::ui {

class BlockDiagramView;
class SliderSpin;

class StructurePanel : public QWidget {
  Q_OBJECT

public:
  explicit StructurePanel(QWidget* parent = nullptr);

  /// Shows `spec`'s structure and parameters, and the diagram of `tuned` when it is the tuning of
  /// this very spec (else `unavailable` when set, or a note that it is being tuned). Emits nothing.
  void showController(const ControllerSpec& spec, const ControllerResult* tuned, const QColor& accent,
                      const QString& unavailable = {});

  QComboBox* structureBox() const { return structure_; }
  QComboBox* placementBox() const { return placement_; }
  QCheckBox* shapingBox() const { return shaping_; }
  /// The control of one of the structure's parameters (CglpPhaseDeg, ResetRatio, TamingRatio,
  /// PciWeight, ShapingCornerHz), or nullptr.
  SliderSpin* control(Parameter p) const;
  BlockDiagramView* diagram() const { return diagram_; }

Q_SIGNALS:
  void edited(const resetlab::ui::ParameterKey& key, double value);
  void editFinished();

private:
  SliderSpin* addControl(const QString& label, double lo, double hi, bool log, int decimals, const QString& suffix,
                         Parameter p, const QString& help);
  void emitEdit(Parameter p, double value, bool finished);

  std::string controller_;
  bool updating_ = false;
  QComboBox* structure_ = nullptr;
  QLabel* summary_ = nullptr;
  QComboBox* placement_ = nullptr;
  QWidget* placementRow_ = nullptr;
  QCheckBox* shaping_ = nullptr;
  QLabel* shapingNote_ = nullptr;
  std::map<Parameter, SliderSpin*> controls_;
  BlockDiagramView* diagram_ = nullptr;
};

}  // namespace resetlab::ui
