// Plot files a plotter takes as they are: SVG in millimetres with one
// Inkscape layer per pen (AxiDraw, vpype, Inkscape), or HPGL (HP and Roland
// plotters, 40 plotter units per millimetre, origin at the page's bottom
// left corner, "SP n" per pen).
#pragma once

#include <string>

#include "plotter/pen_plot.hpp"

namespace silimp {

enum class PlotFormat { Svg, Hpgl };

// By extension: .svg, .hpgl / .plt / .hpg. InputError otherwise.
PlotFormat plotFormatOf(const std::string& path);

std::string plotSvg(const PenPlot& plot);
std::string plotHpgl(const PenPlot& plot);

// Written atomically (whole or not at all).
void writePlot(const std::string& path, const PenPlot& plot);

}  // namespace silimp
