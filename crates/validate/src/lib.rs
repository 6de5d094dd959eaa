//! `ridecheck_validate`: scenario files, both models run side by side, comparisons and reports.
//! (stub: to be implemented)
