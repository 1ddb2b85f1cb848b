//! The legs and the joints a cam drives: the keys of every per-leg and per-joint result, and
//! [`LegMap`], the map from a leg to its result.

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

/// Which leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Leg {
    /// The right leg.
    Right,
    /// The left leg.
    Left,
}

impl Leg {
    /// Both legs, right first (the order of outputs, not of the data).
    pub const BOTH: [Leg; 2] = [Leg::Right, Leg::Left];

    /// Both legs in the order of their names, left first: the order of the keys of every per-leg JSON
    /// object (`strength.json`'s `legs`, a [`LegMap`] serialised), and of the check rows, tables and texts
    /// read from those objects.
    pub const BY_NAME: [Leg; 2] = [Leg::Left, Leg::Right];

    /// The leg whose hip the study's data are (`[gait] data-leg`'s default): the study calls the unshifted
    /// series its left hip and makes the right one by the circular shift.
    pub const STUDY_DATA_LEG: Leg = Leg::Left;

    /// "right" or "left".
    pub fn name(self) -> &'static str {
        match self {
            Leg::Right => "right",
            Leg::Left => "left",
        }
    }

    /// The other leg.
    pub fn other(self) -> Leg {
        match self {
            Leg::Right => Leg::Left,
            Leg::Left => Leg::Right,
        }
    }
}

/// The joint a cam-modulated slider crank drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Joint {
    /// The hip: theta4 = hip flexion + crank offset (`[hip-cam]`).
    Hip,
    /// The knee: theta4 = knee flexion + crank offset (`[knee-cam]`).
    Knee,
}

impl Joint {
    /// "hip" or "knee".
    pub fn name(self) -> &'static str {
        match self {
            Joint::Hip => "hip",
            Joint::Knee => "knee",
        }
    }

    /// Prefix of the cam stage's output files (`cam.json`, `cam_points_<leg>.csv`, `cam_profile_<leg>.svg`):
    /// none for the hip, whose files keep their names, `knee_` for the knee.
    pub fn file_prefix(self) -> &'static str {
        match self {
            Joint::Hip => "",
            Joint::Knee => "knee_",
        }
    }
}

/// A value per leg, for some or both legs: indexed by [`Leg`], iterated in [`Leg::BOTH`] order (or in
/// any order given, [`LegMap::iter_in`]), serialised as a JSON object keyed by the legs' names in
/// [`Leg::BY_NAME`] order (`{"left": .., "right": ..}`, a leg without a value left out): the bytes a
/// `BTreeMap<&str, T>` keyed by the names gives.
#[derive(Debug, Clone, PartialEq)]
pub struct LegMap<T> {
    right: Option<T>,
    left: Option<T>,
}

impl<T> Default for LegMap<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> LegMap<T> {
    /// No leg has a value.
    pub const fn new() -> Self {
        LegMap {
            right: None,
            left: None,
        }
    }

    /// Both legs' values, `value(leg)` for each.
    pub fn both(mut value: impl FnMut(Leg) -> T) -> Self {
        LegMap {
            right: Some(value(Leg::Right)),
            left: Some(value(Leg::Left)),
        }
    }

    fn slot(&self, leg: Leg) -> &Option<T> {
        match leg {
            Leg::Right => &self.right,
            Leg::Left => &self.left,
        }
    }

    fn slot_mut(&mut self, leg: Leg) -> &mut Option<T> {
        match leg {
            Leg::Right => &mut self.right,
            Leg::Left => &mut self.left,
        }
    }

    /// Sets the value of `leg`, returning the one it replaces.
    pub fn insert(&mut self, leg: Leg, value: T) -> Option<T> {
        self.slot_mut(leg).replace(value)
    }

    /// The value of `leg`, if it has one.
    pub fn get(&self, leg: Leg) -> Option<&T> {
        self.slot(leg).as_ref()
    }

    /// The value of `leg`, mutable, if it has one.
    pub fn get_mut(&mut self, leg: Leg) -> Option<&mut T> {
        self.slot_mut(leg).as_mut()
    }

    /// How many legs have a value.
    pub fn len(&self) -> usize {
        usize::from(self.right.is_some()) + usize::from(self.left.is_some())
    }

    /// True when no leg has a value.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The legs with a value and their values, in [`Leg::BOTH`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Leg, &T)> + '_ {
        self.iter_in(Leg::BOTH)
    }

    /// The legs with a value and their values, in the order `order` (e.g. [`Leg::BY_NAME`], the
    /// order of the JSON object's keys).
    pub fn iter_in(&self, order: [Leg; 2]) -> impl Iterator<Item = (Leg, &T)> + '_ {
        order
            .into_iter()
            .filter_map(move |leg| self.get(leg).map(|v| (leg, v)))
    }

    /// The values, in [`Leg::BOTH`] order.
    pub fn values(&self) -> impl Iterator<Item = &T> + '_ {
        self.iter().map(|(_, v)| v)
    }

    /// The values, mutable, in [`Leg::BOTH`] order.
    pub fn values_mut(&mut self) -> impl Iterator<Item = &mut T> + '_ {
        [self.right.as_mut(), self.left.as_mut()]
            .into_iter()
            .flatten()
    }

    /// The map of `f(leg, value)` for every leg with a value.
    pub fn map<U>(&self, mut f: impl FnMut(Leg, &T) -> U) -> LegMap<U> {
        LegMap {
            right: self.right.as_ref().map(|v| f(Leg::Right, v)),
            left: self.left.as_ref().map(|v| f(Leg::Left, v)),
        }
    }
}

impl<T> std::ops::Index<Leg> for LegMap<T> {
    type Output = T;

    /// The value of `leg`; panics when it has none (as a map's index does: use [`LegMap::get`] where a
    /// leg may lack one).
    fn index(&self, leg: Leg) -> &T {
        self.get(leg)
            .unwrap_or_else(|| panic!("no value for the {} leg", leg.name()))
    }
}

impl<T> FromIterator<(Leg, T)> for LegMap<T> {
    /// The map of the pairs; a later value of a leg replaces an earlier one.
    fn from_iter<I: IntoIterator<Item = (Leg, T)>>(pairs: I) -> Self {
        let mut map = LegMap::new();
        for (leg, value) in pairs {
            map.insert(leg, value);
        }
        map
    }
}

impl<T: Serialize> Serialize for LegMap<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.len()))?;
        for (leg, value) in self.iter_in(Leg::BY_NAME) {
            map.serialize_entry(leg.name(), value)?;
        }
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    /// The bytes of today's `BTreeMap<&str, T>` keyed by leg name, compact and pretty, for both legs,
    /// one leg (either) and none; the names' order is the map's ("left" < "right").
    #[test]
    fn a_leg_map_serialises_as_the_map_by_leg_name() {
        let cases: [&[(Leg, f64)]; 4] = [
            &[(Leg::Right, 1.5), (Leg::Left, -2.0)],
            &[(Leg::Right, 3.0)],
            &[(Leg::Left, 4.0)],
            &[],
        ];
        for pairs in cases {
            let ours: LegMap<f64> = pairs.iter().copied().collect();
            let theirs: BTreeMap<&'static str, f64> =
                pairs.iter().map(|&(l, v)| (l.name(), v)).collect();
            assert_eq!(
                serde_json::to_string(&ours).unwrap(),
                serde_json::to_string(&theirs).unwrap()
            );
            assert_eq!(
                serde_json::to_string_pretty(&ours).unwrap(),
                serde_json::to_string_pretty(&theirs).unwrap()
            );
            assert_eq!(ours.len(), theirs.len());
            assert_eq!(ours.is_empty(), theirs.is_empty());
        }
        assert!(Leg::BY_NAME.windows(2).all(|w| w[0].name() < w[1].name()));
    }

    /// Indexed by leg, iterated in `Leg::BOTH` order (or the order given), a leg without a value
    /// absent from every iteration.
    #[test]
    fn a_leg_map_is_indexed_and_iterated_by_leg() {
        let mut m = LegMap::both(|leg| leg.name().len());
        assert_eq!((m[Leg::Right], m[Leg::Left]), (5, 4));
        let legs: Vec<Leg> = m.iter().map(|(l, _)| l).collect();
        assert_eq!(legs, Leg::BOTH);
        let by_name: Vec<Leg> = m.iter_in(Leg::BY_NAME).map(|(l, _)| l).collect();
        assert_eq!(by_name, Leg::BY_NAME);
        for v in m.values_mut() {
            *v *= 10;
        }
        assert_eq!(m.values().copied().collect::<Vec<_>>(), [50, 40]);
        assert_eq!(m.insert(Leg::Left, 7), Some(40));
        let only_left: LegMap<usize> = [(Leg::Left, 1)].into_iter().collect();
        assert_eq!(only_left.get(Leg::Right), None);
        assert_eq!(only_left.iter().collect::<Vec<_>>(), [(Leg::Left, &1)]);
        assert_eq!(only_left.map(|l, v| (l, *v + 1))[Leg::Left], (Leg::Left, 2));
    }
}
