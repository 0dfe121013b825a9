//! The integration tests of the `bikedyn` package, one test binary: the command line's
//! contracts and the designer page's JSON API.

mod common;

mod cli_batch;
mod cli_contract;
mod cli_control;
mod cli_design;
mod cli_geometry;
mod cli_measured;
mod cli_models;
mod cli_output;
mod cli_simulate;
mod cli_speed_check;
mod cli_uncertainty;
mod fuzz;
mod parameter_sets_yaml;
mod reproducers;
mod web_api;
mod web_client;
mod web_fuzz;
mod web_load;
mod web_ranges;
mod web_shutdown;
mod web_slow_clients;
