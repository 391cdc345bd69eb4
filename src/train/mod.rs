//! Training shared by `planmae pretrain` and `planmae finetune`: our own AdamW (its state is
//! saved, which `tch`'s is not), the warm-up + cosine schedule, checkpoints, and the loop; and
//! `bench`, what a training step and a planning forward cost on this machine.

pub mod bench;
pub mod checkpoint;
pub mod dist;
pub mod engine;
pub mod optim;
pub mod profile;
pub mod schedule;

pub use checkpoint::{load_weights, load_weights_where, CheckpointState, WeightReport};
pub use engine::{
    evaluate, full_batches, install_interrupt_handler, train, Interrupted, Losses, NonFinite, Task,
    TrainOptions, TrainSummary, INTERRUPTED,
};
pub use optim::AdamW;
pub use schedule::Schedule;
