/// The end of warnings_push.hpp's scope.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
