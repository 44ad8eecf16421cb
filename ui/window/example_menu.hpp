// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file example_menu.hpp
/// File → Open Example, built from the index of the examples (resources/examples/examples.json,
/// schema `resetlab.examples/1`, compiled into the Qt resource): one entry per example, in the
/// index's order, its sentence as the status tip. The README and resetlab(1) list the same
/// examples (a test holds them to the index).
///
/// An example whose design reads a data file (the measured FRF of example_frf_design.json) has
/// its data copied from the resource into the examples folder of the user's data location
/// (exampleDataFolder()) before it is read, so that a design saved from it keeps finding them.
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "resetlab/design/design.hpp"

class QMenu;

namespace resetlab::ui {

/// One example of the index.
struct Example {
  QString file;         ///< the design file, in resources/examples
  QString title;        ///< the menu entry
  QString description;  ///< one sentence: what it shows, and for whom
  QStringList data;     ///< the files its design reads (beside it), e.g. a measured FRF
};

/// The examples of the built-in index, in its order. Throws InputError naming the key when the
/// index is not a valid `resetlab.examples/1` document.
std::vector<Example> builtinExamples();

/// The folder an example's data files are copied into: "examples" in the application's local
/// data location (QStandardPaths::AppLocalDataLocation).
QString exampleDataFolder();

/// The design of the built-in example `file` (a file of the index), parsed as a design file of
/// that name; its data files are written into exampleDataFolder() first (only where they differ
/// from what is there) and read from there. Throws InputError if `file` is not in the index, a
/// data file cannot be written or the design is invalid.
Design loadBuiltinExample(const QString& file);

/// Adds one action per example of the index to `menu`: its title, its description as status tip;
/// choosing it calls `open(file)`. An invalid index adds one disabled entry that says why.
void addExampleActions(QMenu& menu, const std::function<void(const QString& file)>& open);

}  // namespace resetlab::ui
