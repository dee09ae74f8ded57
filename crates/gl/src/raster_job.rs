//! The context's framebuffer and the rasterizing job that may hold it: a full glBegin/glEnd
//! raster queue is lit and rasterized on the worker threads while the calling thread goes on
//! assembling the next one (as llvmpipe's rasterizer threads draw one scene while the
//! application builds the next). Jobs run one at a time, in order, so the pixels are those of
//! drawing synchronously; every other use of the framebuffer waits for the job first
//! ([`FramebufferSlot::get_mut`]), and glFinish waits too.

use raster::framebuffer::ColorBuffer;
use raster::{ColorFormat, Framebuffer};
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::mpsc::{sync_channel, Receiver};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

/// What a job hands back: the framebuffer and the job's own output (the queue's buffers, to
/// be reused), or the panic that stopped it.
type JobResult<T> = std::thread::Result<(Framebuffer, T)>;

/// The framebuffer's size and formats, known while a job holds the buffers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct FramebufferInfo {
    pub width: usize,
    pub height: usize,
    pub format: ColorFormat,
    /// Depth bits, 0 without a depth buffer.
    pub depth_bits: u32,
    pub stencil: bool,
}

impl FramebufferInfo {
    fn of(fb: &Framebuffer) -> FramebufferInfo {
        FramebufferInfo {
            width: fb.width,
            height: fb.height,
            format: match fb.color {
                ColorBuffer::Rgba8(_) => ColorFormat::Rgba8,
                ColorBuffer::RgbaF32(_) => ColorFormat::RgbaF32,
            },
            depth_bits: fb.depth.as_ref().map_or(0, |d| d.bits),
            stencil: fb.stencil.is_some(),
        }
    }

    /// A cleared framebuffer of this size and format.
    fn new_framebuffer(&self) -> Framebuffer {
        let stencil_bits = if self.stencil { 8 } else { 0 };
        Framebuffer::new(
            self.width,
            self.height,
            self.format,
            self.depth_bits,
            stencil_bits,
        )
    }
}

/// The framebuffer, or the job drawing into it. `T` is what a job returns besides it.
pub(crate) struct FramebufferSlot<T> {
    info: FramebufferInfo,
    /// None while a job holds it.
    fb: Option<Framebuffer>,
    job: Option<Receiver<JobResult<T>>>,
}

impl<T: Send + 'static> FramebufferSlot<T> {
    pub(crate) fn new(fb: Framebuffer) -> Self {
        FramebufferSlot {
            info: FramebufferInfo::of(&fb),
            fb: Some(fb),
            job: None,
        }
    }

    pub(crate) fn info(&self) -> &FramebufferInfo {
        &self.info
    }

    /// Waits for the running job, if any, and returns its output. A job that panicked leaves
    /// a cleared framebuffer of the same format, and its panic continues here (the C ABI
    /// reports it as for any other call).
    pub(crate) fn wait(&mut self) -> Option<T> {
        let rx = self.job.take()?;
        let result = rx
            .recv()
            .unwrap_or_else(|_| Err(Box::new("fixedgl: the rasterizing job was lost")));
        match result {
            Ok((fb, out)) => {
                self.fb = Some(fb);
                Some(out)
            }
            Err(panic) => {
                self.fb = Some(self.info.new_framebuffer());
                resume_unwind(panic)
            }
        }
    }

    /// The framebuffer, once the running job (whose output is dropped) is done.
    pub(crate) fn get_mut(&mut self) -> &mut Framebuffer {
        self.wait();
        self.fb.as_mut().expect("no job holds the framebuffer")
    }

    /// The framebuffer, unless a job holds it.
    pub(crate) fn idle(&self) -> Option<&Framebuffer> {
        self.fb.as_ref()
    }

    /// The framebuffer, once the running job is done.
    pub(crate) fn get(&mut self) -> &Framebuffer {
        self.get_mut()
    }

    /// Replaces the framebuffer (after the running job).
    pub(crate) fn replace(&mut self, fb: Framebuffer) {
        self.wait();
        self.info = FramebufferInfo::of(&fb);
        self.fb = Some(fb);
    }

    /// Replaces the framebuffer (after the running job) and returns the previous one.
    pub(crate) fn swap(&mut self, fb: Framebuffer) -> Framebuffer {
        self.wait();
        self.info = FramebufferInfo::of(&fb);
        self.fb.replace(fb).expect("no job holds the framebuffer")
    }

    /// Runs `job` on the worker pool with the framebuffer, after the running job; `finished`
    /// receives that job's output first. Returns at once.
    pub(crate) fn spawn<F>(&mut self, finished: impl FnOnce(T), job: F)
    where
        F: FnOnce(&mut Framebuffer) -> T + Send + 'static,
    {
        if let Some(out) = self.wait() {
            finished(out);
        }
        let mut fb = self.fb.take().expect("no job holds the framebuffer");
        let (tx, rx) = sync_channel(1);
        raster::threads::pool().spawn(move || {
            let result = catch_unwind(AssertUnwindSafe(move || {
                let out = job(&mut fb);
                (fb, out)
            }));
            // The receiver is gone only when the context was dropped.
            let _ = tx.send(result);
        });
        self.job = Some(rx);
    }
}

impl<T> Drop for FramebufferSlot<T> {
    /// Waits for the running job, so that no work of a dropped context is left running
    /// (its panic, if any, is dropped with it).
    fn drop(&mut self) {
        if let Some(rx) = self.job.take() {
            let _ = rx.recv();
        }
    }
}

/// Work that the first idle worker thread does ahead of the job that needs its result, or
/// that job itself when no thread has started it ([`Ahead::take`]): the next raster queue's
/// lighting, done while the threads finish rasterizing the one before. The work must not
/// wait for other worker-thread tasks (no rayon joins in it), so that a job waiting for it
/// sees it finish.
pub(crate) struct Ahead<T> {
    state: Mutex<AheadState<T>>,
}

type AheadWork<T> = Box<dyn FnOnce() -> T + Send>;

enum AheadState<T> {
    Waiting(AheadWork<T>),
    Running,
    Done(std::thread::Result<T>),
}

impl<T: Send + 'static> Ahead<T> {
    /// Queues `work` on the worker threads.
    pub(crate) fn spawn(work: impl FnOnce() -> T + Send + 'static) -> Arc<Ahead<T>> {
        let a = Arc::new(Ahead {
            state: Mutex::new(AheadState::Waiting(Box::new(work))),
        });
        let b = Arc::clone(&a);
        raster::threads::pool().spawn(move || {
            if let Some(w) = b.claim() {
                let r = catch_unwind(AssertUnwindSafe(w));
                *b.lock() = AheadState::Done(r);
            }
        });
        a
    }

    fn lock(&self) -> MutexGuard<'_, AheadState<T>> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The work, when no thread has started it (it is then running).
    fn claim(&self) -> Option<AheadWork<T>> {
        let mut s = self.lock();
        match std::mem::replace(&mut *s, AheadState::Running) {
            AheadState::Waiting(w) => Some(w),
            other => {
                *s = other;
                None
            }
        }
    }

    /// The work's result: the work is done here when no thread has started it, else waited
    /// for (running other worker-thread tasks meanwhile, on a worker thread). Its panic
    /// continues here.
    pub(crate) fn take(self: Arc<Self>) -> T {
        if let Some(w) = self.claim() {
            return w();
        }
        let r = raster::threads::spin_until(|| {
            let mut s = self.lock();
            match std::mem::replace(&mut *s, AheadState::Running) {
                AheadState::Done(r) => Some(r),
                other => {
                    *s = other;
                    None
                }
            }
        });
        r.unwrap_or_else(|p| resume_unwind(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slot() -> FramebufferSlot<u32> {
        FramebufferSlot::new(Framebuffer::new(4, 2, ColorFormat::Rgba8, 16, 8))
    }

    #[test]
    fn jobs_run_in_order_and_hand_back_their_output() {
        let mut s = slot();
        let mut seen = Vec::new();
        for k in 0..4u8 {
            s.spawn(
                |out| seen.push(out),
                move |fb| {
                    let ColorBuffer::Rgba8(c) = &mut fb.color else {
                        unreachable!()
                    };
                    // Each job sees the previous one's pixels.
                    assert_eq!(c[0][0], k);
                    c[0][0] = k + 1;
                    u32::from(k)
                },
            );
        }
        assert_eq!(s.wait(), Some(3));
        assert_eq!(seen, [0, 1, 2]);
        let ColorBuffer::Rgba8(c) = &s.get().color else {
            unreachable!()
        };
        assert_eq!(c[0][0], 4);
        assert_eq!(s.info().depth_bits, 16);
    }

    #[test]
    fn a_panicking_job_leaves_a_cleared_framebuffer_and_panics_on_wait() {
        let mut s = slot();
        s.spawn(|_| {}, |_| -> u32 { panic!("job failed") });
        let r = catch_unwind(AssertUnwindSafe(|| s.wait()));
        let msg = r.expect_err("the job's panic reaches the waiter");
        assert_eq!(msg.downcast_ref::<&str>(), Some(&"job failed"));
        let fb = s.get();
        assert_eq!((fb.width, fb.height, fb.stencil.is_some()), (4, 2, true));
        assert_eq!(s.wait(), None);
    }

    #[test]
    fn ahead_work_is_done_once_by_a_worker_or_by_the_taker() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let runs = Arc::new(AtomicUsize::new(0));
        let aheads: Vec<_> = (0..64u64)
            .map(|k| {
                let runs = Arc::clone(&runs);
                Ahead::spawn(move || {
                    runs.fetch_add(1, Ordering::SeqCst);
                    (0..1000 * k).sum::<u64>()
                })
            })
            .collect();
        // Taken in order, from a worker thread (as a raster job takes them) and from here.
        let (tx, rx) = std::sync::mpsc::channel();
        let mut it = aheads.into_iter();
        let first: Vec<_> = it.by_ref().take(32).collect();
        raster::threads::pool().spawn(move || {
            let sums: Vec<u64> = first.into_iter().map(Ahead::take).collect();
            tx.send(sums).expect("receiver waits");
        });
        let rest: Vec<u64> = it.map(Ahead::take).collect();
        let sums: Vec<u64> = rx
            .recv()
            .expect("worker sends")
            .into_iter()
            .chain(rest)
            .collect();
        let want: Vec<u64> = (0..64u64).map(|k| (0..1000 * k).sum()).collect();
        assert_eq!(sums, want);
        assert_eq!(runs.load(Ordering::SeqCst), 64);
    }

    #[test]
    fn a_panic_in_ahead_work_continues_in_the_taker() {
        let a = Ahead::spawn(|| -> u32 { panic!("lighting failed") });
        let b = Ahead::spawn(|| 7u32);
        let r = catch_unwind(AssertUnwindSafe(|| a.take()));
        let msg = r.expect_err("the work's panic reaches the taker");
        assert_eq!(msg.downcast_ref::<&str>(), Some(&"lighting failed"));
        assert_eq!(b.take(), 7);
    }
}
