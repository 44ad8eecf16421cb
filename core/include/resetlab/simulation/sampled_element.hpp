// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sampled_element.hpp
/// The element R of the chain (controller.hpp) as the sampled loop runs it: its flow, trigger and
/// jump behind one interface (DESIGN §2, "an element exposes its flow, trigger and jump"). The
/// loop kernels (simulation.hpp, and through them the time domain and the identification sweep),
/// the open-loop response and the C and JSON export (controller_export.hpp) all call it, so an
/// element whose trigger, jump or flow differs (a reset band, a dwell time, the HIGS of DESIGN
/// §3.18–3.19) is one more implementation of it and no edit of any of them.
///
/// Per sample k, from R's input v_k and its trigger signal s_k (C_s(v)_k, or v_k without a
/// shaping filter; computed by the chain only if the element reads it):
///   1. trigger: fired_k from s_k and the trigger's own state, which then advances;
///   2. jump:    if fired_k, the element's state jumps (x_r ← A_ρ x_r for the reset element);
///   3. flow:    u_r,k from the state and v_k, then the state advances over the sample, v_k held.
/// Every element starts at rest: states zero and the trigger as if s_{−1} = 0.
///
/// The first implementation is the reset element of DESIGN §3.1 (zero_crossing_reset.hpp). New
/// ones are built from a flow, a trigger and a jump (hybrid_element.hpp) and made runnable by
/// element_model.hpp, which instantiates the loop kernels for the element's own type, so the
/// sample loop calls it inline and not through this interface.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "resetlab/simulation/c_code.hpp"

namespace resetlab {

namespace detail {
struct DiscreteLoop;  ///< loop_kernel.hpp
struct LoopKernel;    ///< loop_kernel.hpp
}  // namespace detail

/// A coefficient of an element for the JSON export and the report: a number, a vector or a matrix.
struct ElementCoefficient {
  enum class Shape { Number, Vector, Matrix };
  std::string name;  ///< its key in the JSON export: "A", "B", "C", "D", "A_rho", …
  Shape shape = Shape::Number;
  Eigen::MatrixXd value;  ///< 1×1, n×1 or n×n

  /// The same name, shape and entries.
  bool operator==(const ElementCoefficient& other) const;
};

/// One of the three parts of an element, in words and numbers (ASCII: it goes into C comments).
struct ElementPart {
  std::string name;  ///< "zoh", "zero_crossing", "matrix" (x <- A_rho x), "none"
  std::string law;   ///< what it does, one line
  std::string step;  ///< its line of the order of operations; empty if it adds none
  std::vector<ElementCoefficient> coefficients;
};

/// What an element is, for whoever shows or writes it (JSON export, report).
struct ElementDescription {
  ElementPart flow;     ///< its name is the discretisation ("zoh" for the reset element)
  ElementPart trigger;  ///< "none" for an element that never fires
  ElementPart jump;     ///< "none" for an element without a jump
  std::string rule;     ///< when and how it resets, one line ("none" if it never does)

  /// The coefficient of that name in the flow, the jump or the trigger, or null.
  const ElementCoefficient* coefficient(std::string_view name) const;
  /// Every coefficient: the flow's, then the jump's, then the trigger's.
  std::vector<ElementCoefficient> coefficients() const;
  /// R's lines of the order of operations: the jump's then the flow's.
  std::vector<std::string> steps() const;
};

/// R in discrete time (see the file comment). Immutable once built; shared between copies of a
/// DiscreteController.
class SampledElement {
 public:
  virtual ~SampledElement() = default;

  /// Its states (R's part of the controller's state count).
  virtual Eigen::Index order() const = 0;
  /// False for an element without a trigger: the chain then need not compute s_k.
  virtual bool readsTrigger() const = 0;
  virtual ElementDescription describe() const = 0;

  /// The response from rest to v_k with trigger s_k: u_r,k into `output` and 1 where it fired
  /// into `fired`, all four of the same length (precondition).
  virtual void respond(std::span<const double> v, std::span<const double> s, std::span<double> output,
                       std::span<std::uint8_t> fired) const = 0;

  /// The exported C (c_code.hpp). The fields of its state in the state struct, one line each,
  /// indented by four spaces: its states (`States`, at R's place in the chain) or what its trigger
  /// keeps of past samples (`Trigger`, after the chain's states; `int reset_fired` is the
  /// export's). DESIGN §6.4: every state, then the previous trigger.
  enum class CFields { States, Trigger };
  virtual void writeCState(std::ostream& o, const CCode& c, CFields fields) const = 0;
  /// The statements that set those fields to rest.
  virtual void writeCInit(std::ostream& o, const CCode& c, CFields fields) const = 0;
  /// The statements of one step, in the order of the file comment: they read the C expressions
  /// `v` and `s` (R's input and trigger), set s->reset_fired to 1 if it fired and to 0 otherwise,
  /// declare `const <real> <output>` = u_r,k and advance the state.
  virtual void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& s,
                          const std::string& output) const = 0;

  /// The loop kernel of `loop` running this element (element_model.hpp): the closed loop's way in.
  virtual std::unique_ptr<detail::LoopKernel> loopKernel(const detail::DiscreteLoop& loop) const = 0;
};

}  // namespace resetlab
