// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file controller_export.hpp
/// A tuned controller as the code that runs on the rig (DESIGN §3.14, §6.4): exactly the sampled
/// controller the simulation runs (discrete_controller.hpp), written as C99 (one header and one
/// source, no heap, no globals, no library) or as JSON for a user's own runtime. The linear blocks
/// are written here; the element R writes its own state, rest and step (sampled_element.hpp), so
/// any element the simulation runs is exported the same way. The feedforward
/// of the design is a separate function of the reference's position, velocity and acceleration,
/// added to the controller's output as the simulation adds it.
///
/// Files, for a controller whose C name is NAME: resetlab_NAME.h and resetlab_NAME.c (format c),
/// resetlab_NAME.json (format json, schema "resetlab.controller/1", described in resetlab(1)).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "resetlab/design/design.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/simulation/c_code.hpp"  // ExportPrecision
#include "resetlab/simulation/discrete_controller.hpp"
#include "resetlab/study/study.hpp"

namespace resetlab {

enum class ExportFormat { C, Json };
/// Parses "c" or "json"; throws InputError otherwise.
ExportFormat parseExportFormat(const std::string& name);

/// The feedforward force of the design (feedforward.hpp), with the mismatch factor applied:
/// F = m̂ a (acceleration), m̂ a + ĉ v + k̂ x (inverse), 0 (none), in that order of operations.
struct ExportedFeedforward {
  FeedforwardKind kind = FeedforwardKind::None;
  double mass = 0.0;       ///< m̂, kg
  double damping = 0.0;    ///< ĉ, N·s/m
  double stiffness = 0.0;  ///< k̂, N/m
};

/// A named number shown in the exported files' header ("Kp", "f_c (Hz)", "gamma").
struct ExportParameter {
  std::string name;
  double value = 0.0;
};

/// Everything an export writes about one controller.
struct ControllerExport {
  std::string name;          ///< the controller's name in the design
  std::string cName;         ///< NAME of resetlab_NAME_step: a C identifier
  std::string label;
  std::string kind;          ///< its structure in the design file: "pid", "reset_pid", …
  std::string designName;
  std::string designSha256;  ///< of the design file's text
  std::string version = RESETLAB_VERSION;
  std::vector<ExportParameter> parameters;
  DiscreteController controller;
  ExportedFeedforward feedforward;
  /// The stability certificates (certificates.hpp), one line each, the base linear loop first, and the H_β LMI's β and P
  /// where it certifies: what the header's comment states about the controller's stability.
  std::vector<std::string> stability;
};

/// True for a C identifier: a letter or _, then letters, digits or _ (ASCII).
bool isCIdentifier(std::string_view name);
/// The C identifier a name maps to: every other character becomes _, and a leading digit gets a
/// leading _ ("reset-b" → "reset_b", "2dof" → "_2dof").
std::string cIdentifierFor(std::string_view name);

/// The export of controller `name` of a study (its tuning step is enough), whose design was read
/// from `designText`. `cName` overrides the C name (default: the controller's name). Throws
/// InputError if the study has no such controller or the C name is not a C identifier (the
/// message gives the mapped name and how to use it), DesignError if the controller could not be
/// computed or the feedforward needs a stage model the study could not build.
ControllerExport controllerExport(const StudyResult& study, const std::string& name, const std::string& designText,
                                  const std::string& cName = {});

/// The same from a design and its text: runs the study's tuning step for that controller alone.
/// Throws as above, and InputError for an invalid design.
ControllerExport controllerExport(const DesignSource& source, const std::string& name, const std::string& cName = {});

/// One file of an export: its name (no folder) and its text.
struct ExportedFile {
  std::string fileName;
  std::string contents;
};

std::string exportCHeader(const ControllerExport& e, ExportPrecision precision);
std::string exportCSource(const ControllerExport& e, ExportPrecision precision);
/// The JSON of schema "resetlab.controller/1" (the precision is always double).
std::string exportJson(const ControllerExport& e);
/// The files of `format`: the header and the source, or the JSON.
std::vector<ExportedFile> exportFiles(const ControllerExport& e, ExportFormat format, ExportPrecision precision);

/// Writes the files of `format` into the folder `dir`, all or none: every file is first written to
/// a temporary file next to it, and only when all are complete are they renamed into place. A
/// `dir` that does not exist is created when its parent folder exists (and removed again if the
/// files cannot be written). Returns their paths. Throws InputError naming the folder if neither
/// it nor its parent exists, it is not a folder, or it cannot be created or written.
std::vector<std::filesystem::path> writeControllerExport(const ControllerExport& e, ExportFormat format,
                                                         ExportPrecision precision, const std::filesystem::path& dir);

}  // namespace resetlab
