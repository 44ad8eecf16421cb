// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file block_diagram.hpp
/// The block diagram of a controller's Lur'e chain (controller.hpp, DESIGN §3.13),
///   e → C_pre → [R ∥ C_par] → C_pos → u,  C_s on R's trigger,
/// drawn with QPainter. The window's parameter panel and the report draw it with the same
/// function; blocks that are 1 (C_pre, or C_pos around a lone R) or 0 (C_par) are wires and left out.
#include <QColor>
#include <QImage>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <vector>

#include "resetlab/reset/controller.hpp"
#include "resetlab/structures/structure.hpp"

class QPainter;

namespace resetlab::ui {

/// One block of the chain.
struct ChainBlock {
  enum class Role { Pre, Reset, Parallel, Post, Shaping };
  Role role = Role::Post;
  QString symbol;   ///< "C_pre", "R", "C_par", "C_pos", "C_s" (an underscore starts the subscript)
  QString caption;  ///< what it is in this structure: "Σ_nr", "GFORE", "Clegg", "lead · PID", …
  TransferFunction transferFunction;  ///< the block; for R its base linear system C_R(sI − A_R)⁻¹B_R + D_R
};

/// The blocks the diagram draws, in signal order (C_s just before R), captioned by what the
/// structure calls them (`labels`, ControllerResult::chainLabels) or by what they are.
std::vector<ChainBlock> chainBlocks(const Controller& c, const ChainLabels& labels = {});

/// The diagram's own size in its drawing units (about pixels at scale 1).
QSizeF chainDiagramSize(const Controller& c);
/// Draws the diagram into `area`, scaled to fit (never above `maxScale`) and centred. `accent`
/// colours the reset element and its trigger.
void drawChainDiagram(QPainter& painter, const QRectF& area, const Controller& c, const QColor& accent,
                      double maxScale = 1.6, const ChainLabels& labels = {});
/// The diagram as an image at `scale` pixels per drawing unit, on white.
QImage chainDiagramImage(const Controller& c, const QColor& accent, double scale, const ChainLabels& labels = {});

/// The reset matrix A_ρ as text: "0.35" for one state, "diag(0, 1)" for a diagonal one, rows
/// otherwise.
QString displayResetMatrix(const ResetElement& r);
/// The blocks' equations, one line each: "C_pos(s) = …", "R: [R_bl(s)]_{A_ρ}, R_bl(s) = …, A_ρ = …",
/// "C_s(s) = …". Plain text.
QStringList chainEquations(const Controller& c);

}  // namespace resetlab::ui
