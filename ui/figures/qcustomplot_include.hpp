// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file qcustomplot_include.hpp
/// Includes qcustomplot.h in a build with QT_NO_KEYWORDS and/or QT_NO_FOREACH: the header declares
/// its signals and slots with the `signals` / `slots` keywords and iterates with `foreach` in two
/// templates, so for the duration of the include only `signals` / `slots` map to Q_SIGNALS /
/// Q_SLOTS and, when Qt does not define `foreach` (either flag removes it), `foreach (x, c)` maps to
/// a range-based for over c (the two templates iterate over member lists they do not modify).
/// Include this instead of qcustomplot.h.
#if defined(QT_NO_KEYWORDS) && !defined(signals)
#define RESETLAB_QCP_SIGNALS
#define signals Q_SIGNALS
#define slots Q_SLOTS
#endif
#include <QtCore/qforeach.h>  // defines `foreach` unless QT_NO_KEYWORDS or QT_NO_FOREACH
#if !defined(foreach)
#define RESETLAB_QCP_FOREACH
#define foreach(variable, container) for (variable : container)
#endif
#include <qcustomplot.h>
#ifdef RESETLAB_QCP_SIGNALS
#undef signals
#undef slots
#undef RESETLAB_QCP_SIGNALS
#endif
#ifdef RESETLAB_QCP_FOREACH
#undef foreach
#undef RESETLAB_QCP_FOREACH
#endif
