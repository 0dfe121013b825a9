//! The open connections: a cap on their number that sheds the idlest one when a new one
//! arrives at the cap, and the shutdown that asks every one to finish.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::Instant;

use tokio::sync::Notify;

/// What a connection is doing, in the order in which connections are shed: first those that
/// wait for a request without having sent a byte of it, then those sending a request head,
/// then those sending a body. A connection whose request is being answered is never shed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Phase {
    /// Waiting for a request, none of whose bytes has arrived (also while closing).
    Idle,
    /// Reading a request head.
    Head,
    /// Reading a request body.
    Body,
    /// Answering a request.
    Busy,
}

/// Why a connection was asked to stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Stop {
    /// A new connection took its place at the cap.
    Shed,
    /// The server is shutting down.
    Shutdown,
}

impl Stop {
    fn code(self) -> u8 {
        match self {
            Stop::Shed => 1,
            Stop::Shutdown => 2,
        }
    }

    fn from_code(code: u8) -> Option<Stop> {
        match code {
            1 => Some(Stop::Shed),
            2 => Some(Stop::Shutdown),
            _ => None,
        }
    }
}

/// One connection as the registry sees it.
#[derive(Debug)]
struct Handle {
    /// The phase and when it began.
    phase: Mutex<(Phase, Instant)>,
    /// The [`Stop`] asked for, as its code; 0 while none is.
    stop: AtomicU8,
    wake: Notify,
}

impl Handle {
    fn ask_to_stop(&self, stop: Stop) {
        // A shutdown does not replace a shedding: either way the connection closes.
        let _ = self.stop.compare_exchange(0, stop.code(), Ordering::SeqCst, Ordering::SeqCst);
        self.wake.notify_one();
    }

    fn phase(&self) -> (Phase, Instant) {
        *self.phase.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// The connections that the server holds open, at most `cap` of them.
#[derive(Debug)]
pub(super) struct Connections {
    cap: usize,
    registry: Mutex<Registry>,
}

#[derive(Debug, Default)]
struct Registry {
    next_id: u64,
    open: HashMap<u64, Arc<Handle>>,
    shutting_down: bool,
}

impl Connections {
    pub fn new(cap: usize) -> Arc<Connections> {
        Arc::new(Connections { cap, registry: Mutex::new(Registry::default()) })
    }

    fn registry(&self) -> MutexGuard<'_, Registry> {
        self.registry.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// A place for a new connection: at the cap, the one that has waited longest in the
    /// lowest [`Phase`] below [`Phase::Busy`] is asked to stop and gives up its place.
    /// `None` when every open connection is busy answering, or the server shuts down.
    pub fn admit(self: &Arc<Self>) -> Option<Slot> {
        let mut registry = self.registry();
        if registry.shutting_down {
            return None;
        }
        if registry.open.len() >= self.cap {
            let (&id, _) = registry
                .open
                .iter()
                .map(|(id, handle)| (id, handle.phase()))
                .filter(|(_, (phase, _))| *phase < Phase::Busy)
                .min_by_key(|(_, phase_and_start)| *phase_and_start)?;
            let shed = registry.open.remove(&id).expect("the connection is open");
            shed.ask_to_stop(Stop::Shed);
        }
        let id = registry.next_id;
        registry.next_id += 1;
        let handle = Arc::new(Handle {
            phase: Mutex::new((Phase::Idle, Instant::now())),
            stop: AtomicU8::new(0),
            wake: Notify::new(),
        });
        registry.open.insert(id, Arc::clone(&handle));
        Some(Slot { id, handle, connections: Arc::clone(self) })
    }

    /// Asks every open connection to finish: an idle one closes at once, one that is being
    /// answered after its answer; no connection is admitted any more.
    pub fn shut_down(&self) {
        let mut registry = self.registry();
        registry.shutting_down = true;
        for handle in registry.open.values() {
            handle.ask_to_stop(Stop::Shutdown);
        }
    }

    /// The number of connections open now.
    #[cfg(test)]
    fn open(&self) -> usize {
        self.registry().open.len()
    }
}

/// A connection's place among the open ones, given up when dropped.
#[derive(Debug)]
pub(super) struct Slot {
    id: u64,
    handle: Arc<Handle>,
    connections: Arc<Connections>,
}

impl Slot {
    /// Records that the connection is now in `phase` (its start time changes only when the
    /// phase does).
    pub fn enter(&self, phase: Phase) {
        let mut current = self.handle.phase.lock().unwrap_or_else(PoisonError::into_inner);
        if current.0 != phase {
            *current = (phase, Instant::now());
        }
    }

    pub fn phase(&self) -> Phase {
        self.handle.phase().0
    }

    /// The stop asked for, if any.
    pub fn stop_asked(&self) -> Option<Stop> {
        Stop::from_code(self.handle.stop.load(Ordering::SeqCst))
    }

    /// Waits until the connection is asked to stop.
    pub async fn stopped(&self) -> Stop {
        loop {
            if let Some(stop) = self.stop_asked() {
                return stop;
            }
            // `notify_one` keeps a permit when nobody waits, so no request is lost between
            // the check and the wait.
            self.handle.wake.notified().await;
        }
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        self.connections.registry().open.remove(&self.id);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_the_cap_the_idlest_connection_is_shed_and_a_busy_one_never() {
        let connections = Connections::new(3);
        let busy = connections.admit().unwrap();
        busy.enter(Phase::Busy);
        let reading = connections.admit().unwrap();
        reading.enter(Phase::Head);
        let idle = connections.admit().unwrap();
        assert_eq!(connections.open(), 3);

        let first = connections.admit().unwrap();
        assert_eq!(idle.stop_asked(), Some(Stop::Shed), "the idle one goes first");
        assert_eq!(reading.stop_asked(), None);
        first.enter(Phase::Busy);
        let _second = connections.admit().unwrap();
        assert_eq!(reading.stop_asked(), Some(Stop::Shed), "then the one still sending its head");
        assert_eq!(connections.open(), 3);
        assert!(connections.admit().is_some(), "the newest, idle, makes room");
        assert_eq!(busy.stop_asked(), None);

        // Only busy connections left: the newcomer is refused.
        let connections = Connections::new(1);
        let only = connections.admit().unwrap();
        only.enter(Phase::Busy);
        assert!(connections.admit().is_none());
        drop(only);
        assert!(connections.admit().is_some(), "a closed connection frees its place");
    }

    #[test]
    fn a_shutdown_reaches_every_connection_and_admits_no_more() {
        let connections = Connections::new(4);
        let slots: Vec<Slot> = (0..2).map(|_| connections.admit().unwrap()).collect();
        connections.shut_down();
        assert!(slots.iter().all(|slot| slot.stop_asked() == Some(Stop::Shutdown)));
        assert!(connections.admit().is_none());
    }
}
