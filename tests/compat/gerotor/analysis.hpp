// Transitional, test-only: the old name of gerotor/geometric_analysis.hpp, kept for tests/test_study.cpp
// while that file is split in a parallel branch. Delete this folder once the split files include
// "gerotor/geometric_analysis.hpp" and "gerotor/analyze.hpp" (issue #12).
#pragma once
#include "gerotor/geometric_analysis.hpp"
