//! Undo and redo: snapshots of what the user can change, kept up to `UNDO_DEPTH` deep.

use super::*;

impl AppState {
    pub(super) fn snapshot(&self) -> Snapshot {
        Snapshot {
            design: self.design,
            tracker: self.tracker.clone(),
            selected: self.selected,
            params: self.params,
            reference: self.reference,
            trail: self.trail.clone(),
            ranges: self.ranges,
        }
    }

    /// Remembers the current state so that [`AppState::undo`] can return to it. Called by every
    /// discrete change, and once at the start of a drag.
    pub fn checkpoint(&mut self) {
        if self.undo.len() == UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(self.snapshot());
        self.redo.clear();
    }

    /// Whether there is something to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is something to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Returns to the state before the last change.
    pub fn undo(&mut self) -> bool {
        let Some(s) = self.undo.pop() else {
            return false;
        };
        self.redo.push(self.snapshot());
        self.restore(s);
        true
    }

    /// Makes the last undone change again.
    pub fn redo(&mut self) -> bool {
        let Some(s) = self.redo.pop() else {
            return false;
        };
        if self.undo.len() == UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(self.snapshot());
        self.restore(s);
        true
    }

    pub(super) fn restore(&mut self, s: Snapshot) {
        self.stop_motion();
        self.design = s.design;
        self.tracker = s.tracker;
        self.selected = s.selected;
        self.params = s.params;
        self.reference = s.reference;
        self.trail = s.trail;
        self.ranges = s.ranges;
        self.touch();
    }
}
