//! Batches: the typed [`Batch`], and the seeded, shuffled, prefetching loader over shards.

pub mod batch;
pub mod loader;
pub mod transform;

pub use batch::Batch;
pub use loader::{Loader, LoaderOptions, SplitSource};
