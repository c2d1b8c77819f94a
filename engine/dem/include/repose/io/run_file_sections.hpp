// Parts of the run file parser, one file per section; repose prepare checks its data files with
// the same functions, so that a bad value is named in the file that holds it.
#pragma once
#include "repose/io/json_cursor.hpp"
#include "repose/run/simulation_spec.hpp"

namespace repose::io {

void parse_materials(const JsonCursor& doc, SimulationSpec& spec);
// One entry of "materials" (named `name`) and the values of one entry of "interactions" (its
// pair aside): shared with repose prepare, which checks data/materials.json with them so that
// a bad value is named in that file rather than in the run it assembles.
Material parse_material(const JsonCursor& m, const std::string& name);
Interaction parse_interaction_values(const JsonCursor& in);
void parse_templates(const JsonCursor& doc, SimulationSpec& spec);
void parse_walls(const JsonCursor& doc, SimulationSpec& spec);
Region parse_region(const JsonCursor& r);
// The "contact" block (defaults for what it leaves out); a run file's old "rolling_model" key
// is refused with the block that replaces it.
ContactChoice parse_contact(const JsonCursor& doc);
// Every non-zero optional interaction property (rolling_friction, cohesion_energy_density) must
// be read by one of the selected models.
void check_pair_properties(const JsonCursor& doc, const ContactChoice& choice);
int material_index(const JsonCursor& c, const std::string& key, const SimulationSpec& spec);

}  // namespace repose::io
