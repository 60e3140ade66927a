find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# One module per instruction set, the same source each time: geoik/_core.py imports the best
# one the CPU runs (or the one GEOIK_ISA names). "base" is the target's baseline (SSE2 on
# x86-64); on x86-64 also AVX2 + FMA and AVX-512 (F, DQ, VL, BW: what Eigen's 512-bit packets
# use). "native" (-march=native) only when asked for, by GEOIK_PYTHON_ISAS.
set(GEOIK_ISA_FLAGS_base "")
set(GEOIK_ISA_FLAGS_avx2 -mavx2 -mfma)
set(GEOIK_ISA_FLAGS_avx512 -mavx512f -mavx512dq -mavx512vl -mavx512bw -mavx2 -mfma)
set(GEOIK_ISA_FLAGS_native -march=native)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(GEOIK_DEFAULT_ISAS base avx2 avx512)
else()
  set(GEOIK_DEFAULT_ISAS base)
endif()
set(GEOIK_PYTHON_ISAS "" CACHE STRING
    "Instruction sets the Python module is built for (base, avx2, avx512, native; empty: the default set)")
set(isas ${GEOIK_PYTHON_ISAS})
if(NOT isas)
  set(isas ${GEOIK_DEFAULT_ISAS})
endif()
if(NOT "base" IN_LIST isas)
  message(FATAL_ERROR "GEOIK_PYTHON_ISAS must include base (geoik/_core.py asks it for the CPU's features)")
endif()

foreach(isa IN LISTS isas)
  if(NOT DEFINED GEOIK_ISA_FLAGS_${isa})
    message(FATAL_ERROR "GEOIK_PYTHON_ISAS: unknown instruction set '${isa}'")
  endif()
  pybind11_add_module(_core_${isa} MODULE module.cpp reach.cpp)
  # One translation unit (CMake's unity build): the two files share pybind11's, Eigen's and
  # the families' templates, compiled once so (measured here, the AVX-512 module alone with
  # its link: 106 CPU-s as two units, 94 as one).
  set_target_properties(_core_${isa} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_compile_definitions(_core_${isa} PRIVATE GEOIK_MODULE=_core_${isa} GEOIK_ISA="${isa}")
  target_compile_options(_core_${isa} PRIVATE ${GEOIK_ISA_FLAGS_${isa}})
  target_link_libraries(_core_${isa} PRIVATE geoik::geoik Threads::Threads)
  install(TARGETS _core_${isa} DESTINATION geoik)
endforeach()

# The general 6R solver: its own module, built once (bindings/general_6r.cpp says why).
pybind11_add_module(_general_6r MODULE general_6r.cpp)
target_link_libraries(_general_6r PRIVATE geoik::geoik)
install(TARGETS _general_6r DESTINATION geoik)

# psi on 7R arms that are not SRS: its own module, built once (bindings/sew_search.cpp says why).
pybind11_add_module(_sew_search MODULE sew_search.cpp)
target_link_libraries(_sew_search PRIVATE geoik::geoik Threads::Threads)
install(TARGETS _sew_search DESTINATION geoik)
