//! Flight plans: 4-D waypoints and their sampling ([`plan`]), the ten generated missions
//! ([`generator`]), WGS84 <-> local frame ([`geo`]) and GeoJSON ([`geojson`]). Pure: no I/O.

pub mod generator;
pub mod geo;
pub mod geojson;
pub mod plan;

pub use generator::{HELD_OUT_PATHS, N_PATHS, TRAINING_PATHS, generate};
pub use plan::{FlightPlan, Mission, PlanError, Waypoint};
