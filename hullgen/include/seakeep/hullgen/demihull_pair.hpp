// Catamaran / SES demihull pairs: two identical demihulls whose centreplanes lie at y = +-s/2
// (hull.hpp, Hull::demihull_separation). The stations hold one demihull, symmetric about its
// own centreplane; hydrostatics count both hulls (volume, waterplane, parallel-axis I_T) while
// sections and strip theory see one demihull (the strip solver is monohull: seakeep rao refuses
// a pair; interaction between the hulls is not modelled).
#pragma once

#include "seakeep/hullgen/parametric.hpp"

namespace seakeep::hullgen {

struct DemihullPairParameters {
  WigleyParameters demihull;  // its beam is the demihull's beam
  double separation = 0.0;    // between the demihulls' centreplanes [m], > demihull beam
  void validate() const;
};

Hull wigley_catamaran(const DemihullPairParameters& p);

}  // namespace seakeep::hullgen
