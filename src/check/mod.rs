//! What a run is checked against and what the reader is told: [`golden`]
//! (snapshot comparison within statistical tolerances), [`review`] (the
//! committed outputs of two revisions compared, for a pull request) and
//! [`report`] (the generated parts of the literate report) and its verdict
//! table.

pub mod golden;
pub mod references;
pub mod report;
pub mod review;
mod verdict;
