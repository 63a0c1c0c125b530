#pragma once
// OMPL 1.5's GNAT header uses std::cout without including <iostream>: the order matters.
// clang-format off
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
// clang-format on
