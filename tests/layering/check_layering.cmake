# The layering check: no source file includes a header of a higher layer.
#   cmake -DROOT=<source tree> -P check_layering.cmake
# Exits non-zero and lists every offending include. The layers, lowest first (docs/architecture.md):
#
#   rank  layer          folders
#   0     core           datasets/core
#   1     datasets       datasets (the vocabulary, packs and loaders)
#   2     forest engine  models/forest/engine (problem-independent: knows no frame, no hand)
#   3     models         models (every other family and the shared model-file header)
#   4     labeling       labeling
#   5     train          train
#   6     eval           eval (scoring)
#   7     predict        eval/predict (the prediction stage: runs models, reports against labels)
#   8     bench          <any layer>/bench (leaf executables' benchmarks, which compare layers)
#
# A file may include a header of its own rank or below; a command's main file (hf_*_main.cpp) may also
# include the bench/ folder beside it, the benchmark its `bench` subcommand runs. Tests are not
# checked: they test any layer.
if(NOT ROOT)
  message(FATAL_ERROR "check_layering: give -DROOT=<source tree>")
endif()

# The rank of a path relative to ROOT; -1 for paths outside the layered folders.
function(layer_rank path out)
  if(path MATCHES "^(datasets|models|labeling|train|eval)/(.*/)?bench/")
    set(r 8)
  elseif(path MATCHES "^eval/predict/")
    set(r 7)
  elseif(path MATCHES "^eval/")
    set(r 6)
  elseif(path MATCHES "^train/")
    set(r 5)
  elseif(path MATCHES "^labeling/")
    set(r 4)
  elseif(path MATCHES "^models/forest/engine/")
    set(r 2)
  elseif(path MATCHES "^models/")
    set(r 3)
  elseif(path MATCHES "^datasets/core/")
    set(r 0)
  elseif(path MATCHES "^datasets/")
    set(r 1)
  else()
    set(r -1)
  endif()
  set(${out} ${r} PARENT_SCOPE)
endfunction()

set(names core datasets "forest engine" models labeling train eval predict bench)
file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/datasets/*.hpp ${ROOT}/datasets/*.cpp ${ROOT}/models/*.hpp ${ROOT}/models/*.cpp
     ${ROOT}/labeling/*.hpp ${ROOT}/labeling/*.cpp ${ROOT}/train/*.hpp ${ROOT}/train/*.cpp
     ${ROOT}/eval/*.hpp ${ROOT}/eval/*.cpp)
set(violations 0)
set(checked 0)
foreach(src ${sources})
  layer_rank(${src} from)
  if(from LESS 0)
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${ROOT}/${src} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"]+\"")
  foreach(line ${includes})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" header "${line}")
    layer_rank(${header} to)
    if(to LESS 0)
      continue()  # a header beside the file or a third-party one
    endif()
    get_filename_component(src_dir ${src} DIRECTORY)
    get_filename_component(src_name ${src} NAME)
    if(to EQUAL 8 AND src_name MATCHES "^hf_.*_main\\.cpp$" AND header MATCHES "^${src_dir}/bench/[^/]+$")
      continue()
    endif()
    if(to GREATER from)
      list(GET names ${from} from_name)
      list(GET names ${to} to_name)
      message("layering: ${src} (${from_name}) includes ${header} (${to_name}, a higher layer)")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "layering: no source files under ${ROOT}")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "layering: ${violations} include(s) from a lower layer to a higher one")
endif()
message("layering: ${checked} files, every include at its own layer or below")
