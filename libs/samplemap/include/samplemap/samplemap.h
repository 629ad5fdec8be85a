// samplemap::core in one include: reading aligned 2-D laser logs, learning sample-based maps
// (samples by Eq. 2.1, the reducers of Ch. 3, the optimisers of Ch. 4), evaluating them (Ch. 2)
// and scoring scans against them for localisation. Needs Eigen only: no MRPT, no cairo (those
// are samplemap/mrpt.h and samplemap/output.h).
#pragma once

#include "samplemap/defaults.h"
#include "samplemap/version.h"

#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/model_size.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/freespace/free_space.h"
#include "samplemap/freespace/space_queries.h"
#include "samplemap/geometry/grid_frame.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/log_reader.h"
#include "samplemap/io/map_file.h"
#include "samplemap/io/point_file_reader.h"
#include "samplemap/io/point_file_writer.h"
#include "samplemap/learning/learn.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/localisation/scan_likelihood.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "samplemap/optimisers/kmeans.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/optimisers/simulated_annealing.h"
#include "samplemap/reducers/reduce.h"
#include "samplemap/types.h"
