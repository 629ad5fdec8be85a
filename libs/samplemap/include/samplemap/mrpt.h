// samplemap::samplemap, the MRPT 2.5 side, in one include: reading MRPT's logs, converting its
// observations, aligning odometry logs, the metric map CSampleBasedMap and its 3-D scene.
#pragma once

#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/occupancy_grid.h"
#include "samplemap/mrpt/register_classes.h"
#include "samplemap/mrpt/scan_alignment.h"
#include "samplemap/mrpt/scan_conversion.h"
#include "samplemap/mrpt/scene_export.h"
