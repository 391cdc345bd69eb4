//! Plan-MAE pretraining: the masking rules of MTR, MRR, MNR (masks.rs).

pub mod masks;
