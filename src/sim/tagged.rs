//! Reading the scenario's tagged objects (`{"kind": "constant", "cd": 0.2}`) by hand: serde's
//! derive of an internally tagged enum buffers the whole object before it knows its kind,
//! which cost the page's bundle three times as much code as reading each member into its place
//! and choosing the kind at the end. The errors are serde's own: a missing or unknown kind, an
//! unknown member (with the kind's members as the ones expected), a missing or repeated one.

use serde::de::{self, Deserialize, IgnoredAny, MapAccess};

/// The members of one object as they are read: the kind, and the first member that no kind
/// has (refused once the kind is known, naming that kind's members).
pub(crate) struct Tagged {
    tag: &'static str,
    kind: Option<String>,
    unknown: Option<String>,
}

impl Tagged {
    /// An object whose kind is named by member `tag`.
    pub fn new(tag: &'static str) -> Tagged {
        Tagged { tag, kind: None, unknown: None }
    }

    /// Reads the value of `key` if it is the tag; otherwise notes it as unknown (the first
    /// such) and skips its value.
    pub fn read_other<'de, A: MapAccess<'de>>(
        &mut self,
        map: &mut A,
        key: String,
    ) -> Result<(), A::Error> {
        if key == self.tag {
            return read_once(map, &mut self.kind, self.tag);
        }
        if self.unknown.is_none() {
            self.unknown = Some(key);
        }
        map.next_value::<IgnoredAny>()?;
        Ok(())
    }

    /// The index of the object's kind in `kinds`, once every member is read, and no member
    /// that the kind does not have: `given` is each member's name and whether it was given,
    /// `kind_members` the members of each kind.
    pub fn kind<E: de::Error>(
        self,
        kinds: &'static [&'static str],
        kind_members: &[&'static [&'static str]],
        given: &[(&str, bool)],
    ) -> Result<usize, E> {
        let kind = self.kind.ok_or_else(|| E::missing_field(self.tag))?;
        let index = kinds
            .iter()
            .position(|k| *k == kind)
            .ok_or_else(|| E::unknown_variant(&kind, kinds))?;
        let allowed = kind_members[index];
        let foreign = given.iter().find(|(name, is)| *is && !allowed.contains(name));
        match (self.unknown, foreign) {
            (Some(name), _) => Err(E::unknown_field(&name, allowed)),
            (None, Some((name, _))) => Err(E::unknown_field(name, allowed)),
            (None, None) => Ok(index),
        }
    }
}

/// Reads the value of member `name` into `slot`, refusing it given twice.
pub(crate) fn read_once<'de, A, T>(
    map: &mut A,
    slot: &mut Option<T>,
    name: &'static str,
) -> Result<(), A::Error>
where
    A: MapAccess<'de>,
    T: Deserialize<'de>,
{
    if slot.is_some() {
        return Err(de::Error::duplicate_field(name));
    }
    *slot = Some(map.next_value()?);
    Ok(())
}

/// The value of member `name`, refused as missing if it was not given.
pub(crate) fn required<T, E: de::Error>(slot: Option<T>, name: &'static str) -> Result<T, E> {
    slot.ok_or_else(|| E::missing_field(name))
}

#[cfg(test)]
mod tests {
    use crate::drag::DragModel;
    use crate::recovery::Deployment;
    use crate::scenario::MotorSpec;
    use serde::de::DeserializeOwned;

    fn error_of<T: DeserializeOwned + std::fmt::Debug>(json: &str) -> String {
        serde_json::from_str::<T>(json).unwrap_err().to_string()
    }

    #[test]
    fn every_kind_reads_back_what_it_writes() {
        let motors = [
            MotorSpec::Constant { thrust_n: 2e4, fuel_mass_kg: 500.0, burn_rate_kg_s: 5.0 },
            MotorSpec::Builtin { name: "C6".into() },
            MotorSpec::Eng { file_text: "; x\n".into(), motor: None },
            MotorSpec::Eng { file_text: "; x\n".into(), motor: Some("C6".into()) },
        ];
        for motor in motors {
            let json = serde_json::to_string(&motor).unwrap();
            assert_eq!(serde_json::from_str::<MotorSpec>(&json).unwrap(), motor, "{json}");
        }
        let drags = [DragModel::Constant { cd: 0.3 }, DragModel::transonic_example()];
        for drag in drags {
            let json = serde_json::to_string(&drag).unwrap();
            assert_eq!(serde_json::from_str::<DragModel>(&json).unwrap(), drag, "{json}");
        }
        let deployments = [
            Deployment::Burnout { delay_s: 5.0 },
            Deployment::Apogee { delay_s: 1.0 },
            Deployment::Altitude { altitude_m: 150.0 },
        ];
        for deploy in deployments {
            let json = serde_json::to_string(&deploy).unwrap();
            assert_eq!(serde_json::from_str::<Deployment>(&json).unwrap(), deploy, "{json}");
        }
        // The kind may come last, and an eng motor's name may be null.
        let late = r#"{"file_text": "; x\n", "motor": null, "kind": "eng"}"#;
        let eng = MotorSpec::Eng { file_text: "; x\n".into(), motor: None };
        assert_eq!(serde_json::from_str::<MotorSpec>(late).unwrap(), eng);
    }

    #[test]
    fn wrong_objects_get_serdes_messages() {
        let cases = [
            (error_of::<DragModel>(r#"{"cd": 0.2}"#), "missing field `kind`"),
            (error_of::<DragModel>(r#"{"kind": "wavy", "cd": 0.2}"#), "unknown variant `wavy`"),
            (
                error_of::<DragModel>(r#"{"kind": "constant", "cd": 0.2, "points": []}"#),
                "unknown field `points`, expected `cd`",
            ),
            (
                error_of::<DragModel>(r#"{"kind": "constant", "cdd": 0.2}"#),
                "unknown field `cdd`, expected `cd`",
            ),
            (error_of::<DragModel>(r#"{"kind": "mach_table"}"#), "missing field `points`"),
            (
                error_of::<DragModel>(r#"{"kind": "constant", "cd": 0.2, "cd": 0.3}"#),
                "duplicate field `cd`",
            ),
            (
                error_of::<MotorSpec>(r#"{"kind": "builtin", "name": "C6", "thrust_n": 1}"#),
                "unknown field `thrust_n`, expected `name`",
            ),
            (
                error_of::<MotorSpec>(r#"{"kind": "constant", "thrust_n": 1, "fuel_mass_kg": 2}"#),
                "missing field `burn_rate_kg_s`",
            ),
            (
                error_of::<MotorSpec>(r#"{"kind": "constant", "thrust_n": "lots"}"#),
                "invalid type: string \"lots\", expected f64",
            ),
            (
                error_of::<Deployment>(r#"{"at": "apogee", "altitude_m": 100}"#),
                "unknown field `altitude_m`, expected `delay_s`",
            ),
            (error_of::<Deployment>(r#"{"delay_s": 1}"#), "missing field `at`"),
            (error_of::<Deployment>(r#"{"at": 3, "delay_s": 1}"#), "invalid type: integer `3`"),
            (error_of::<Deployment>(r#""apogee""#), "invalid type: string \"apogee\""),
        ];
        for (message, expected) in cases {
            assert!(message.starts_with(expected), "{message:?} does not start with {expected:?}");
        }
    }
}
