# C++ tests of the core: float and double instantiation, no heap on solve paths, round trips.
# The families and the shared pieces in one program; the general 6R solver apart, double and
# float each in a program of its own, so that the build runs them on two cores: its fixed-size
# 24x24 eigenproblem is 5.7 CPU minutes of compile under the sanitizers (both scalars).
add_executable(geoik_test_core test_core.cpp test_families.cpp test_srs.cpp test_sew_search.cpp)
# Compiled as one translation unit: the four files instantiate many of the same templates
# (the lanes, Eigen's fixed sizes, the solvers they share), which separate units compile
# once each. Measured here under the sanitizers: 109 CPU-s against 160 for the four apart.
set_target_properties(geoik_test_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
add_executable(geoik_test_general_6r test_general_6r.cpp)
add_executable(geoik_test_general_6r_float test_general_6r_float.cpp)
set(GEOIK_TESTS geoik_test_core geoik_test_general_6r geoik_test_general_6r_float)
if(GEOIK_SANITIZE)
  # Any report is an error: UBSan must not recover, so ctest sees a failing exit code.
  # UBSan's null and vptr checks are left out: they instrument every member call of Eigen's
  # expression templates (a fifth of test_core.cpp's compile time, 223 s against 171 s with
  # both sanitizers here), ASan reports a load through a null pointer itself, and no class
  # here is polymorphic. So is its alignment check, which instruments every load and store
  # (test_srs.cpp: 27 s with UBSan without it, 49 s with it, 21 s with neither; the whole
  # build 628 CPU-s with it, 460 without; the tests run 55 s against 34 s): Eigen asserts
  # its own objects' alignment (NDEBUG is undone below), an aligned SIMD load faults on a
  # misaligned address, and no code here casts a pointer to a wider type. Bounds, shifts,
  # overflow and the rest stay.
  set(GEOIK_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=null,vptr,alignment
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # The general 6R solver in float is the double program's code with another scalar (fixed
  # sizes, no lanes): what it adds is float's precision, so it is built without the
  # sanitizers, a third of their compile time (68 s against 223 s for test_core.cpp).
  set(GEOIK_UNSANITIZED geoik_test_general_6r_float)
endif()
foreach(test ${GEOIK_TESTS})
  target_link_libraries(${test} PRIVATE geoik::geoik)
  target_compile_options(${test} PRIVATE ${GEOIK_ARCH_FLAGS})
  # Eigen checks its allocations only with this defined, and through eigen_assert, so NDEBUG
  # is undone here even in a Release build.
  target_compile_definitions(${test} PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(${test} PRIVATE -UNDEBUG)
  target_compile_options(${test} PRIVATE -Wall -Wextra -Wdouble-promotion -Werror)
  if(GEOIK_NATIVE)
    # GCC 12 reports its own AVX-512 intrinsics (_mm512_undefined_*) as uninitialised once
    # inlined into our code: a false positive, kept as a warning.
    target_compile_options(${test} PRIVATE -Wno-error=uninitialized
                           -Wno-error=maybe-uninitialized)
  endif()
  if(GEOIK_SANITIZE AND NOT test IN_LIST GEOIK_UNSANITIZED)
    target_compile_options(${test} PRIVATE ${GEOIK_SANITIZE_FLAGS})
    target_link_options(${test} PRIVATE ${GEOIK_SANITIZE_FLAGS})
  endif()
  add_test(NAME ${test} COMMAND ${test})
endforeach()

# Explicit instantiation of every template for both scalars is a check of the compile alone (no
# code of it runs), so it is built without the sanitizers, and only checked: -fsyntax-only
# instantiates every template and reports what a compile would, but generates no code (and
# writes no object, which nothing links). Measured here: 47 CPU-s against 95 s at -O0 (and
# 216 s when it was a sanitized test). With no object to find up to date, it would run at
# every build: it is built when named (tests/test_cpp.py names it).
add_library(geoik_test_instantiate OBJECT EXCLUDE_FROM_ALL instantiate.cpp)
target_link_libraries(geoik_test_instantiate PRIVATE geoik::geoik)
target_compile_options(geoik_test_instantiate PRIVATE ${GEOIK_ARCH_FLAGS} -fsyntax-only -Wall
                       -Wextra -Wdouble-promotion -Werror)
