//! The integration tests of the `bikedyn` package, one test binary: the command line's
//! contracts and the designer page's JSON API.

mod common;

mod cli_contract;
mod cli_design;
mod cli_geometry;
mod cli_models;
mod cli_simulate;
mod cli_speed_check;
mod fuzz;
mod reproducers;
mod web_api;
