// samplemap::output in one include: maps and charts drawn as PNG, SVG or PDF. cairo draws them
// inside the library; these headers need only the core's (Eigen).
#pragma once

#include "samplemap/output/figure.h"
#include "samplemap/output/line_chart.h"
#include "samplemap/output/map_picture.h"
