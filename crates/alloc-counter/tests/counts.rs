//! The counter sees allocations (so the no-allocation tests can fail).

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

#[test]
fn an_allocation_is_counted_and_arithmetic_is_not() {
    let before = alloc_counter::allocations();
    let x: f64 = (0..10).map(|i| i as f64).sum();
    assert_eq!(alloc_counter::allocations(), before, "{x}");
    let v = std::hint::black_box(vec![1u8; 64]);
    assert!(alloc_counter::allocations() > before, "{}", v.len());
}
