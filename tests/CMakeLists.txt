# deal.II-style tests: NAME.prm is run by the regolith executable, NAME.cc is
# compiled against the library; stdout is compared with NAME.output
# (or NAME.mpirun=N.output) by numdiff.
set(TEST_TARGET regolith)
set(TEST_LIBRARIES regolith_lib)
set(TEST_TIME_LIMIT 300)
deal_ii_pickup_tests()
