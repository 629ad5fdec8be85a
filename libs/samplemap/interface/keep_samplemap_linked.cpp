// Compiled into every target that links the CMake target samplemap::samplemap (its
// INTERFACE_SOURCES). MRPT finds CSampleBasedMap through registration that runs when
// libsamplemap loads, and a program that uses only MRPT's generic API (an .ini and
// CMultiMetricMap) names nothing of libsamplemap, so a linker run with --as-needed drops the
// library and the map class with it. Calling registerClasses() from here names the library.
#include "samplemap/mrpt/register_classes.h"

namespace {
[[maybe_unused]] const bool samplemap_classes_registered =
    (samplemap::mrpt_adapter::registerClasses(), true);
}  // namespace
