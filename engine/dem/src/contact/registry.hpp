// The contact sub-models, one line each: adding a model is its header and one entry in its
// kind's list. The first model of a list is the default of a run file that names none.
#pragma once
#include "contact/cohesion_linear.hpp"
#include "contact/cohesion_none.hpp"
#include "contact/damping_viscoelastic.hpp"
#include "contact/model_list.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/rolling_cdt.hpp"
#include "contact/rolling_constant_torque.hpp"
#include "contact/rolling_epsd.hpp"
#include "contact/rolling_epsd2.hpp"
#include "contact/tangential_mindlin.hpp"

namespace repose::contact {

using NormalModels = ModelList<HertzNormal>;
using DampingModels = ModelList<ViscoelasticDamping>;
using TangentialModels = ModelList<MindlinTangential>;
using RollingModels = ModelList<RollingConstantTorque, RollingCdt, RollingEpsd, RollingEpsd2>;
using CohesionModels = ModelList<NoCohesion, LinearCohesion>;

}  // namespace repose::contact
