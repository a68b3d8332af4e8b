# libFuzzer targets (clang): built when SELFSIM_BUILD_FUZZ is on.
