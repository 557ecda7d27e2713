//! FK and Jacobian must not allocate per call: counted with a global allocator, on the test's
//! own thread only (the test harness's threads allocate at times of their own: a CI run counted
//! 4 such allocations over the 1000 calls).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use robot::{JointVector, RobotModel};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn kinematics_calls_allocate_nothing() {
    let model = RobotModel::builtin();
    let mut data = model.data::<f64>();
    let q = JointVector::from_fn(|i, _| 0.1 * i as f64);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for _ in 0..1000 {
        model.tcp_pose_and_jacobian(&q, &mut data);
        model.forward_kinematics(&q, &mut data);
        let p = data.tcp.translation;
        std::hint::black_box(model.point_jacobian(&data, 8, &p));
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), before);
}
