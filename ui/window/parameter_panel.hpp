// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file parameter_panel.hpp
/// The parameter panel: the controller being edited (its structure with that structure's own
/// parameters and block diagram, structure_panel.hpp; buttons to add and remove controllers), the
/// crossover of every controller, the stage (collapsible: the model's m, c, k or a measured FRF
/// with its fitted model, the delay, and which of the two the analysis uses), the scenario's rest
/// after the last move, and which controllers the plots show. It emits edits. Given a session, it shows the session's design and result on screen, and makes
/// its edits on the session's document and its choice of shown controllers the session's.
#include <QStringList>
#include <QWidget>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/study/study.hpp"
#include "window/design_edit.hpp"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QToolButton;
class QVBoxLayout;

namespace resetlab::ui {

class Session;
class SliderSpin;
class StructurePanel;

class ParameterPanel : public QWidget {
  Q_OBJECT

public:
  /// Without a session the panel only shows what it is given and emits the edits.
  explicit ParameterPanel(Session* session = nullptr, QWidget* parent = nullptr);

  /// Shows the design's values (rebuilds the per-controller rows when the controllers changed).
  /// Emits nothing.
  void setDesign(const Design& design);
  /// What the last study found about the stage: the fit of a measured FRF (shown, and its values
  /// put in the model's disabled controls while the data are used) and the stage's description.
  void setStageResult(const StudyResult& study);
  /// The last study: the block diagram draws its tuned controllers and the "auto" parameters show
  /// what the rules solved, or it says `error` when the design as a whole could not be computed.
  void setStudy(std::shared_ptr<const StudyResult> study, const QString& error = {});

  /// The "analyse on" choice: 0 the model, 1 the measured FRF.
  QComboBox* stageBasisBox() const { return stageBasis_; }

  /// Chooses the controller whose structure and parameters the panel edits.
  void selectController(const std::string& name);
  std::string selectedController() const;

  StructurePanel* structurePanel() const { return structure_; }
  /// The slider of the edited controller's parameter `key` ("gamma", "alpha", "phase_margin_deg"),
  /// its "auto" box, its list of choices (StructurePanel), or nullptr where it has none.
  SliderSpin* control(const std::string& key) const;
  QCheckBox* autoBox(const std::string& key) const;
  QComboBox* choiceBox(const std::string& key) const;
  /// The crossover control of a controller, or nullptr.
  SliderSpin* crossoverControl(const std::string& controller) const;
  /// The control of a parameter of the whole design (isDesignParameter: kMass …), or nullptr.
  SliderSpin* designControl(const std::string& key) const;

Q_SIGNALS:
  void edited(const resetlab::ui::ParameterKey& key, const resetlab::ParameterValue& value);
  void editFinished();
  /// The user chose to analyse on the measured FRF (true) or on the model (false).
  void stageBasisChosen(bool measured);
  /// The user asked to import a measured FRF.
  void importFrfRequested();
  /// The user asked to add a controller, or to remove the one being edited.
  void addControllerRequested();
  void removeControllerRequested(const std::string& controller);

private:
  void connectSession();
  /// Shows the session's result on screen.
  void showResult();
  /// Ticks the boxes of the session's shown controllers.
  void showShown();
  QWidget* buildControllerGroup();
  QWidget* buildStageGroup();
  QWidget* buildScenarioGroup();
  void rebuildControllerRows(const Design& design);
  void showSelected();
  SliderSpin* addControl(QVBoxLayout* layout, const QString& label, double lo, double hi, bool log, int decimals,
                         const QString& suffix, const std::string& key, const QString& help);

  Session* session_;
  Design design_;
  std::vector<std::string> names_;
  std::shared_ptr<const StudyResult> study_;
  QString studyError_;
  bool updating_ = false;

  QComboBox* controllerCombo_ = nullptr;
  StructurePanel* structure_ = nullptr;
  QVBoxLayout* crossoverLayout_ = nullptr;
  std::map<std::string, SliderSpin*> crossovers_;
  QVBoxLayout* shownLayout_ = nullptr;
  std::map<std::string, QCheckBox*> shown_;
  std::map<std::string, SliderSpin*> designControls_;
  QLabel* stageSummary_ = nullptr;
  QLabel* stageNote_ = nullptr;
  QComboBox* stageBasis_ = nullptr;
  QLabel* stageFit_ = nullptr;
};

}  // namespace resetlab::ui
