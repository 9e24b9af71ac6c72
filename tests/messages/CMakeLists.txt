# The messages contract: plain structs and the seed mixer shared by engine, referee and agents.
mslsim_add_test_suite(NAME messages_tests SOURCES test_seed_mix.cpp LIBS messages)
