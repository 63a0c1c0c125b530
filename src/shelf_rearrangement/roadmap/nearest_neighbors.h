#pragma once
// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
