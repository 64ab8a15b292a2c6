// Figures of aligned curves, drawn with PLplot (Debian libplplot-dev, cairo drivers): the
// prediction as a line over the measured points, amplitude above and, when the file gives
// phases, phase below. PLplot stays inside compare/src (linked PRIVATE).
#pragma once

#include <string>

#include "seakeep/compare/align.hpp"

namespace seakeep::compare::detail {

// Writes `stem`.svg and `stem`.png (900 x 620 px, or 900 x 900 with a phase panel).
void plot_curve(const AlignedCurve& curve, const std::string& title, const std::string& stem);

}  // namespace seakeep::compare::detail
