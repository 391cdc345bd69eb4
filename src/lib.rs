//! planmae: Plan-MAE pretraining, fine-tuning and evaluation for integrated prediction and
//! planning (Ren et al., "Self-supervised Pretraining for Integrated Prediction and Planning of
//! Automated Vehicles"). Data flows scenario -> features -> shards -> data (batches) -> model ->
//! pretrain / finetune (through train) -> eval -> report; each stage is one module. The command
//! line lives in the binary (`src/cmd/`), not here.

pub mod autocast;
pub mod config;
pub mod data;
pub mod eval;
pub mod features;
pub mod finetune;
pub mod geometry;
pub mod model;
pub mod pretrain;
pub mod progress;
pub mod report;
pub mod scenario;
pub mod shards;
pub mod sim;
pub mod train;
pub mod util;
