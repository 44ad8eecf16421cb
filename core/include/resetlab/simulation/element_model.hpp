// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file element_model.hpp
/// What makes an element type runnable: ElementModel<E> implements the SampledElement interface
/// (sampled_element.hpp) for a value E (usually a HybridElement of hybrid_element.hpp) and, in
/// loopKernel(), instantiates the series and chain kernels for E itself, so that the sample loop
/// calls E's step inline — there is no virtual call per sample. An element's file includes this
/// header and returns makeSampledElement(E{…}); nothing else changes for it (zero_crossing_reset.cpp
/// is the first).
#include <memory>
#include <span>

#include "resetlab/simulation/chain_kernel.hpp"
#include "resetlab/simulation/hybrid_element.hpp"
#include "resetlab/simulation/sampled_element.hpp"
#include "resetlab/simulation/series_kernel.hpp"

namespace resetlab {

namespace detail {

/// The chain without R: w = v (a linear controller). The kernels' element when there is none.
struct NoElement {
  static constexpr int kOrder = 0;
  static constexpr bool kReadsTrigger = false;
  struct State {};
  State rest() const { return {}; }
  bool within(const State&, double) const { return true; }
  ElementOutput step(State&, double v, double) const { return {v, false}; }
};

/// The kernel of `loop` with the element E: the series kernel where it applies, else the chain's.
template <class E>
std::unique_ptr<LoopKernel> makeLoopKernel(const DiscreteLoop& loop, const E& element) {
  if (std::unique_ptr<LoopKernel> series = makeSeriesKernel(loop, element)) return series;
  return std::make_unique<ChainKernel<E>>(loop, element);
}

/// The kernel that runs `loop` (element_model.cpp): the one its element instantiated for its own
/// type (SampledElement::loopKernel), or for a linear controller the chain without R's.
std::unique_ptr<LoopKernel> makeKernel(const DiscreteLoop& loop);

}  // namespace detail

/// The SampledElement of an element value E (hybrid_element.hpp's interface).
template <class E>
class ElementModel final : public SampledElement {
 public:
  explicit ElementModel(E element) : element_(std::move(element)) {}

  const E& element() const { return element_; }

  Eigen::Index order() const override { return element_.order(); }
  bool readsTrigger() const override { return E::kReadsTrigger; }
  ElementDescription describe() const override { return element_.describe(); }

  void respond(std::span<const double> v, std::span<const double> s, std::span<double> output,
               std::span<std::uint8_t> fired) const override {
    typename E::State x = element_.rest();
    for (std::size_t k = 0; k < v.size(); ++k) {
      const ElementOutput step = element_.step(x, v[k], s[k]);
      output[k] = step.output;
      fired[k] = step.fired ? 1 : 0;
    }
  }

  void writeCState(std::ostream& o, const CCode& c, CFields fields) const override {
    element_.writeCState(o, c, fields);
  }
  void writeCInit(std::ostream& o, const CCode& c, CFields fields) const override { element_.writeCInit(o, c, fields); }
  void writeCStep(std::ostream& o, const CCode& c, const std::string& v, const std::string& s,
                  const std::string& output) const override {
    element_.writeCStep(o, c, v, s, output);
  }

  std::unique_ptr<detail::LoopKernel> loopKernel(const detail::DiscreteLoop& loop) const override {
    return detail::makeLoopKernel(loop, element_);
  }

 private:
  E element_;
};

/// `element` behind the SampledElement interface.
template <class E>
std::shared_ptr<const SampledElement> makeSampledElement(E element) {
  return std::make_shared<const ElementModel<E>>(std::move(element));
}

}  // namespace resetlab
