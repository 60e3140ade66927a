/// Included at the top of every header that names SIMD packet types, with warnings_pop.hpp
/// at its end: a packet type as a template argument (lanes::Pack<T, __m512d>) drops the type's
/// alignment attribute, which GCC reports at every use, by default. Packets are only held by
/// value here, where it does not matter. (No #pragma once: it is included again each time.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
#endif
