//! `util::tune_allocator` (as `planmae` starts): afterwards a 64 MiB block on the main thread,
//! where the training loop allocates its activations, comes from glibc's heap instead of a
//! fresh mapping (glibc's default for a block this size, whose pages then fault in one by one
//! when first written). A plain `main` (harness = false): libtest would run it on another
//! thread, whose arena mmaps large blocks whatever the settings.

fn mapped_blocks() -> usize {
    // SAFETY: mallinfo2 only reads glibc's allocator statistics.
    unsafe { libc::mallinfo2() }.hblks
}

/// Live mmapped blocks before and while a 64 MiB block is held.
fn around_a_large_block() -> (usize, usize) {
    let before = mapped_blocks();
    // black_box: an allocation the optimiser can see through may be elided.
    let block = std::hint::black_box(vec![1u8; 64 << 20]);
    let during = mapped_blocks();
    drop(std::hint::black_box(block));
    (before, during)
}

fn main() {
    if planmae::util::MALLOC_ENV
        .iter()
        .any(|v| std::env::var_os(v).is_some())
    {
        assert!(
            !planmae::util::tune_allocator(),
            "the user's settings are left alone"
        );
        println!("allocator: skipped (glibc MALLOC_* settings in the environment)");
        return;
    }
    // The default first, so that the test shows the difference it claims.
    let (before, during) = around_a_large_block();
    assert_eq!(during, before + 1, "glibc's default mmaps a 64 MiB block");
    assert!(planmae::util::tune_allocator());
    let (before, during) = around_a_large_block();
    assert_eq!(
        during, before,
        "a 64 MiB block was mmapped after tune_allocator"
    );
    println!("allocator: tuned; a 64 MiB block came from the heap");
}
