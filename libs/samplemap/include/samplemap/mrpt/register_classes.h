// Registering CSampleBasedMap with MRPT, in a header of its own so that the source file the
// CMake target samplemap::samplemap adds to its consumers compiles without MRPT's headers.
#pragma once

namespace samplemap::mrpt_adapter {

/// Registers CSampleBasedMap with MRPT: its class, for archives, and its map definition, for
/// `[MetricMap] CSampleBasedMap_count=N`. Loading libsamplemap already does this; the function
/// exists so that a program names the library, which keeps a linker that drops libraries no
/// object uses (`-Wl,--as-needed`, the default of Ubuntu's toolchain) from dropping it and
/// with it the registration. A target that links samplemap::samplemap with CMake calls it
/// without writing a line (the target adds keep_samplemap_linked.cpp to it); a program built
/// another way, or one linking samplemap privately into a static library, calls it itself.
/// The first call registers again (the same entries); later calls do nothing.
void registerClasses();

}  // namespace samplemap::mrpt_adapter
