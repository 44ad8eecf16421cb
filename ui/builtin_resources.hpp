// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file builtin_resources.hpp
/// The files compiled into the ui library as a Qt resource (resources/resetlab.qrc): the window
/// icon, the examples (resources/examples: their index, designs and data, under "examples/") and
/// the built-in tour.
#include <QByteArray>
#include <QString>

#include "resetlab/tour/tour.hpp"

namespace resetlab::ui {

/// Registers the resource (once; the window, the report and the tests call it before reading).
void initBuiltinResources();
/// The contents of ":/resetlab/<name>" ("tour.json", "examples/remedy_design.json"). Throws
/// InputError if this build does not have it.
QByteArray builtinResource(const QString& name);
/// The built-in tour (resources/tour/tour.json), parsed. Throws InputError.
Tour builtinTour();

}  // namespace resetlab::ui
