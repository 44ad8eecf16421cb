// SPDX-License-Identifier: GPL-3.0-or-later
/// @file controller_export.cpp
/// What an export knows about a controller (its C name, gains, discrete blocks, feedforward), and
/// writing its files all or none.
#include "resetlab/export/controller_export.hpp"

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/sha256.hpp"
#include "resetlab/base/text_file.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/stability/certificates.hpp"

namespace resetlab {

namespace {

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The gains a rig engineer checks against the design (its structure's tuned values by their
// analyze --json keys), frequencies in Hz.
std::vector<ExportParameter> parametersOf(const ControllerResult& c) {
  std::vector<ExportParameter> p{{"Kp", c.kp}, {"f_c (Hz)", radPerSecToHz(c.crossover)}};
  if (c.gamma) p.push_back({"gamma", *c.gamma});
  for (const TunedValue& v : c.tunedValues)
    if (v.text.empty()) p.push_back({v.key, v.value});
  return p;
}

ExportedFeedforward feedforwardOf(const StudyResult& study) {
  const FeedforwardSpec& spec = study.design.scenario.feedforward;
  ExportedFeedforward f;
  f.kind = spec.kind;
  if (spec.kind == FeedforwardKind::None) return f;
  if (!study.simulated)
    throw DesignError("the feedforward inverts the stage model, and there is none: " +
                      study.stageError.value_or("the stage could not be modelled"));
  const MassSpringDamper& m = study.simulated->model;
  f.mass = spec.mismatch * m.mass;
  if (spec.kind == FeedforwardKind::Inverse) {
    f.damping = spec.mismatch * m.damping;
    f.stiffness = spec.mismatch * m.stiffness;
  }
  return f;
}

}  // namespace

ExportFormat parseExportFormat(const std::string& name) {
  if (name == "c") return ExportFormat::C;
  if (name == "json") return ExportFormat::Json;
  throw InputError("--format must be c or json, got '" + name + "'");
}

bool isCIdentifier(std::string_view name) {
  if (name.empty() || !isLetter(name.front())) return false;
  for (const char c : name)
    if (!isLetter(c) && !isDigit(c)) return false;
  return true;
}

std::string cIdentifierFor(std::string_view name) {
  std::string out;
  if (name.empty() || isDigit(name.front())) out.push_back('_');
  for (const char c : name) out.push_back(isLetter(c) || isDigit(c) ? c : '_');
  return out;
}

ControllerExport controllerExport(const StudyResult& study, const std::string& name, const std::string& designText,
                                  const std::string& cName) {
  const ControllerResult* c = study.find(name);
  if (!c) throw InputError("the design has no controller named '" + name + "'");
  const std::string identifier = cName.empty() ? name : cName;
  if (!isCIdentifier(identifier)) {
    throw InputError((cName.empty() ? "controller name '" : "C name '") + identifier +
                     "' is not a C identifier (ASCII letters, digits and _, not starting with a digit), so it cannot "
                     "name resetlab_NAME_step; it maps to '" + cIdentifierFor(identifier) +
                     "': pass --c-name " + cIdentifierFor(identifier) + " to export it under that name");
  }
  if (!c->ok()) throw DesignError(*c->error);
  ControllerExport e;
  e.name = name;
  e.cName = identifier;
  e.label = c->spec.label;
  e.kind = c->spec.kind;
  e.designName = study.design.name;
  e.designSha256 = sha256Hex(designText);
  e.parameters = parametersOf(*c);
  e.controller = discreteController(c->controller, study.design.samplingHz);
  e.feedforward = feedforwardOf(study);
  e.stability.push_back(std::string("base linear loop: ") + baseLinearVerdict(c->stability));
  for (const CertificateRecord& r : certificateRecords(c->controller, c->stability)) {
    if (!r.applies) continue;
    e.stability.push_back(r.key + ": " + r.verdict + (r.margin ? ", margin " + formatNumber(*r.margin, 4) : std::string()));
  }
  if (const auto& lmi = c->stability.lmi; lmi && lmi->verdict == HBetaVerdict::Certified) {
    std::string beta = "beta =";
    for (Eigen::Index i = 0; i < lmi->beta.size(); ++i) beta += " " + formatNumber(lmi->beta(i), 10);
    e.stability.push_back(beta + " (P_rho normalised to lambda_max = 1)");
    for (Eigen::Index i = 0; i < lmi->p.rows(); ++i) {
      std::string row = i == 0 ? "P = [" : "     ";
      for (Eigen::Index j = 0; j < lmi->p.cols(); ++j) row += " " + formatNumber(lmi->p(i, j), 10);
      e.stability.push_back(row + (i + 1 == lmi->p.rows() ? " ]" : ""));
    }
  }
  return e;
}

ControllerExport controllerExport(const DesignSource& source, const std::string& name, const std::string& cName) {
  if (!source.design.find(name)) throw InputError(source.origin + ": the design has no controller named '" + name + "'");
  StudyRequest request;
  request.only = {name};
  const std::shared_ptr<const StudyResult> study = runStudy(source.design, request);
  return controllerExport(*study, name, source.text, cName);
}

std::vector<ExportedFile> exportFiles(const ControllerExport& e, ExportFormat format, ExportPrecision precision) {
  const std::string base = "resetlab_" + e.cName;
  if (format == ExportFormat::Json) return {{base + ".json", exportJson(e)}};
  return {{base + ".h", exportCHeader(e, precision)}, {base + ".c", exportCSource(e, precision)}};
}

std::vector<std::filesystem::path> writeControllerExport(const ControllerExport& e, ExportFormat format,
                                                         ExportPrecision precision, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // A new folder is made only inside an existing one, and removed again if the files fail.
  bool created = false;
  if (!fs::exists(dir, ec)) {
    const fs::path folder = dir.has_filename() ? dir : dir.parent_path();  // "rig/" is the folder "rig"
    const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
      throw InputError(dir.string() + ": no such folder to export into, nor its parent " + parent.string() +
                       "; nothing was written");
    if (!fs::create_directory(folder, ec))
      throw InputError(dir.string() + ": cannot create the folder (" + ec.message() + "); nothing was written");
    created = true;
  }
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder; nothing was written");
  std::vector<std::pair<fs::path, std::string>> files;
  std::vector<fs::path> paths;
  for (ExportedFile& f : exportFiles(e, format, precision)) {
    paths.push_back(dir / f.fileName);
    files.emplace_back(paths.back(), std::move(f.contents));
  }
  try {
    writeFilesAtomically(files);
  } catch (const InputError&) {
    if (created) fs::remove(dir, ec);
    throw;
  }
  return paths;
}

}  // namespace resetlab
