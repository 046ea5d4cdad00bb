// The translation unit that builds the test programs' precompiled header (see CMakeLists.txt);
// it defines nothing.
