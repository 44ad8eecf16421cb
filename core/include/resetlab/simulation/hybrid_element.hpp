// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file hybrid_element.hpp
/// A sampled element (sampled_element.hpp) as its three parts, the flow, the trigger and the jump
/// (STYLE: Drake's bouncing ball), each a small value type with an inline per-sample function for
/// the kernels and its own C for the export. A part is one file; an element is a HybridElement
/// of three of them, made runnable by element_model.hpp. The step of sample k is
///   fired = trigger.fires(s_k);  if (fired) jump.apply(x);  u_r = flow.step(x, v_k),
/// the order of sampled_element.hpp.
///
/// A flow F (the element's state x, its output and its advance over one sample):
///   static constexpr int kOrder;  (its states, or Eigen::Dynamic)   using State = …;
///   State rest() const;  bool within(const State&, double bound) const;
///   double step(State&, double v) const;  (u_r from x and v, then x advances with v held)
///   Eigen::Index order() const;  ElementPart describe() const;  std::string cField() const;
///   void writeCState(std::ostream&, const CCode&) const;  void writeCInit(…) const;  (R's states)
///   void writeCStep(std::ostream&, const CCode&, const std::string& v, const std::string& out) const;
/// A trigger T (when the element fires, from s_k and a state of its own):
///   static constexpr bool kReads;  (false: never fires, s_k is not needed)   using State = …;
///   State rest() const;  bool fires(State&, double s) const;  ElementPart describe() const;
///   void writeCState(…) const;  void writeCInit(…) const;  (what it keeps of past samples)
///   void writeCFire(std::ostream&, const CCode&, const std::string& s, const std::string& fire) const;
///     (declares `const int fire` and advances the trigger's state)
/// A jump J (what firing does to the flow's state):
///   template <class S> void apply(S& flowState) const;  ElementPart describe() const;
///   void writeC(std::ostream&, const CCode&, const std::string& field, const std::string& fire) const;
///     (the statement "if (fire) …" on the flow's state field)
#include <ostream>
#include <string>

#include <Eigen/Dense>

#include "resetlab/simulation/sampled_element.hpp"

namespace resetlab {

/// What one step of an element gives: u_r,k and whether it fired at k.
struct ElementOutput {
  double output;
  bool fired;
};

/// The trigger of an element that never fires (a flow alone, e.g. one that projects its state).
struct NoTrigger {
  static constexpr bool kReads = false;
  struct State {};
  State rest() const { return {}; }
  bool fires(State&, double) const { return false; }
  ElementPart describe() const;
  void writeCState(std::ostream&, const CCode&) const {}
  void writeCInit(std::ostream&, const CCode&) const {}
  void writeCFire(std::ostream& o, const CCode& c, const std::string& s, const std::string& fire) const;
};

/// The jump of an element that keeps its state when it fires.
struct NoJump {
  template <class S>
  void apply(S&) const {}
  ElementPart describe() const;
  void writeC(std::ostream&, const CCode&, const std::string&, const std::string&) const {}
};

/// The description of an element from those of its parts: the rule says when and how it resets
/// ("none" if its trigger never `fires`).
ElementDescription describeElement(ElementPart flow, ElementPart trigger, ElementPart jump, bool fires);

/// A flow, a trigger and a jump, in the order of the file comment.
template <class Flow, class Trigger, class Jump>
struct HybridElement {
  static constexpr int kOrder = Flow::kOrder;
  static constexpr bool kReadsTrigger = Trigger::kReads;
  struct State {
    typename Flow::State flow;
    typename Trigger::State trigger;
  };

  Flow flow;
  Trigger trigger;
  Jump jump;

  State rest() const { return {flow.rest(), trigger.rest()}; }
  bool within(const State& x, double bound) const { return flow.within(x.flow, bound); }
  ElementOutput step(State& x, double v, double s) const {
    const bool fired = trigger.fires(x.trigger, s);
    if (fired) jump.apply(x.flow);
    return {flow.step(x.flow, v), fired};
  }

  Eigen::Index order() const { return flow.order(); }
  ElementDescription describe() const {
    return describeElement(flow.describe(), trigger.describe(), jump.describe(), Trigger::kReads);
  }
  // The flow's state is R's states; the trigger's, what it keeps of past samples.
  void writeCState(std::ostream& o, const CCode& c, SampledElement::CFields fields) const {
    if (fields == SampledElement::CFields::States)
      flow.writeCState(o, c);
    else
      trigger.writeCState(o, c);
  }
  void writeCInit(std::ostream& o, const CCode& c, SampledElement::CFields fields) const {
    if (fields == SampledElement::CFields::States)
      flow.writeCInit(o, c);
    else
      trigger.writeCInit(o, c);
  }
  void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& s,
                  const std::string& output) const {
    trigger.writeCFire(o, c, s, "fire");
    o << "    s->reset_fired = fire;\n";
    jump.writeC(o, c, flow.cField(), "fire");
    flow.writeCStep(o, c, v, output);
  }
};

}  // namespace resetlab
