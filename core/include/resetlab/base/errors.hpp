// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file errors.hpp
/// The two kinds of failure the core reports to its callers. Both carry a message written for the
/// user: it names what is wrong and what was expected.
#include <stdexcept>
#include <string>

namespace resetlab {

/// Bad input: a malformed design file, an out-of-range parameter, a bad command-line value.
/// The command line maps it to exit code 2.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A well-formed design that cannot be computed: unreachable phase margin, infeasible lead,
/// diverging simulation. The command line maps it to exit code 3.
class DesignError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace resetlab
