#pragma once
// Every constraint kind, for users who want them all.
#include "engine/constraints/BallConstraint.h"
#include "engine/constraints/ConstantSpeedConstraint.h"
#include "engine/constraints/CoordinateClamp.h"
#include "engine/constraints/CoordinateCouplerConstraint.h"
#include "engine/constraints/CoordinateLock.h"
#include "engine/constraints/NoSlip1DConstraint.h"
#include "engine/constraints/PointInPlaneConstraint.h"
#include "engine/constraints/PointOnLineConstraint.h"
#include "engine/constraints/PrescribedMotionConstraint.h"
#include "engine/constraints/RodConstraint.h"
#include "engine/constraints/WeldConstraint.h"
