// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file structure_panel.hpp
/// The structure of the controller being edited and its parameters: a choice among the
/// structures the window builds (a general reset chain from a file is shown as it is), the
/// structure's summary, the block diagram of the tuned chain, one control per editable parameter
/// of its descriptors (a slider for a number, with an "auto" box where the rule can solve it; a
/// list for a choice), and the shaping filter of the reset trigger. The crossover of every
/// controller stays in the parameter panel. It emits edits; the document applies them.
#include <QColor>
#include <QWidget>
#include <map>
#include <optional>
#include <string>

#include "resetlab/study/study.hpp"
#include "window/design_edit.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QVBoxLayout;

namespace resetlab::ui {

class BlockDiagramView;
class SliderSpin;

class StructurePanel : public QWidget {
  Q_OBJECT

public:
  explicit StructurePanel(QWidget* parent = nullptr);

  /// Shows `spec`'s structure and parameters (the values "auto" takes from `tuned` when it is the
  /// tuning of this very spec), and the diagram of `tuned` (else `unavailable` when set, or a note
  /// that it is being tuned). Emits nothing.
  void showController(const ControllerSpec& spec, const ControllerResult* tuned, const QColor& accent,
                      const QString& unavailable = {});

  QComboBox* structureBox() const { return structure_; }
  /// The controls of the shown structure's parameter `key`, or nullptr where it has none: the
  /// slider of a number, the "auto" box of a number the rule can solve, the list of a choice.
  SliderSpin* control(const std::string& key) const;
  QCheckBox* autoBox(const std::string& key) const;
  QComboBox* choiceBox(const std::string& key) const;
  QCheckBox* shapingBox() const { return shaping_; }
  SliderSpin* shapingCornerControl() const { return shapingCorner_; }
  /// The reset law's selector ("zero crossing", "band", "dwell", "band and dwell"), its band δ
  /// (nm), its dwell Δ (ms), and the amplitude A (nm of e) at which the band's DF is shown.
  QComboBox* lawBox() const { return law_; }
  SliderSpin* bandControl() const { return band_; }
  SliderSpin* dwellControl() const { return dwell_; }
  SliderSpin* dfAmplitudeControl() const { return dfAmplitude_; }
  QLabel* lawNote() const { return lawNote_; }
  /// The amplitude the band's DF is shown at until the user moves it (the scenario's
  /// identification amplitude), m.
  void setDefaultDfAmplitude(double amplitude);
  BlockDiagramView* diagram() const { return diagram_; }

Q_SIGNALS:
  void edited(const resetlab::ui::ParameterKey& key, const resetlab::ParameterValue& value);
  void editFinished();

private:
  /// The controls of one structure, built the first time it is shown.
  struct Page {
    QWidget* widget = nullptr;
    std::map<std::string, SliderSpin*> numbers;
    std::map<std::string, QCheckBox*> autos;
    std::map<std::string, QComboBox*> choices;
    QLabel* fileNote = nullptr;  // the parameters edited in the design file
  };
  Page& pageOf(const Structure& structure);
  void showValues(Page& page, const Structure& structure, const ControllerSpec& spec, const ControllerResult* tuned);
  void emitEdit(const std::string& key, const ParameterValue& value, bool finished);

  std::string controller_;
  std::string kind_;
  bool updating_ = false;
  QComboBox* structure_ = nullptr;
  QLabel* summary_ = nullptr;
  BlockDiagramView* diagram_ = nullptr;
  QVBoxLayout* pages_ = nullptr;
  std::map<std::string, Page> pageByKind_;
  QCheckBox* shaping_ = nullptr;
  SliderSpin* shapingCorner_ = nullptr;
  QLabel* shapingNote_ = nullptr;
  QComboBox* law_ = nullptr;
  QLabel* lawLabel_ = nullptr;  ///< "Reset law", shown with law_
  SliderSpin* band_ = nullptr;
  SliderSpin* dwell_ = nullptr;
  SliderSpin* dfAmplitude_ = nullptr;
  bool amplitudeChosen_ = false;
  QLabel* lawNote_ = nullptr;
  ControllerSpec shownSpec_;
  std::optional<Controller> shownController_;
  void showLawNote();
};

}  // namespace resetlab::ui
