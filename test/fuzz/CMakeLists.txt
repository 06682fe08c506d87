# The fuzz harnesses, built without libFuzzer and run over the regression
# corpus: the seeds, every input that ever made a harness fail, and the
# malformed-input files of that format (scripts/run_fuzzers.sh fuzzes them
# with clang's libFuzzer).
# One runner for the five readers' corpora: the format comes from the environment.
add_executable(fuzz_corpus_readers run_corpus.cpp fuzz_readers.cpp)
target_link_libraries(fuzz_corpus_readers PRIVATE CGAL::Simplicial_complex_d)
foreach(format off ply txt sc xyz)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${format}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/../Simplicial_complex_d/bad_input/${format}_*)
  add_test(NAME fuzz_corpus_${format} COMMAND fuzz_corpus_readers ${inputs})
  set_tests_properties(fuzz_corpus_${format} PROPERTIES ENVIRONMENT FUZZ_EXTENSION=.${format})
endforeach()
add_executable(fuzz_corpus_reconstructions run_corpus.cpp fuzz_reconstructions.cpp)
target_link_libraries(fuzz_corpus_reconstructions PRIVATE CGAL::Tangential_complex_reconstruction CGAL::Witness_complex)
file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/reconstructions/*)
add_test(NAME fuzz_corpus_reconstructions COMMAND fuzz_corpus_reconstructions ${inputs})
set_tests_properties(fuzz_corpus_off fuzz_corpus_ply fuzz_corpus_txt fuzz_corpus_sc fuzz_corpus_xyz fuzz_corpus_reconstructions
  PROPERTIES LABELS fast PASS_REGULAR_EXPRESSION "inputs replayed")
