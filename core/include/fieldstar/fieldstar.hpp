// fieldstar: umbrella header. Link fieldstar::core.
#pragma once

#include "fieldstar/apf.hpp"
#include "fieldstar/astar.hpp"
#include "fieldstar/basins.hpp"
#include "fieldstar/config.hpp"
#include "fieldstar/debug_draw.hpp"
#include "fieldstar/events.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/fusion.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/modified_astar.hpp"
#include "fieldstar/params.hpp"
#include "fieldstar/path.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/types.hpp"
#include "fieldstar/world.hpp"
