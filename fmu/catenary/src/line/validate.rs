//! Turns the raw [`LineFile`] into a validated [`Line`], naming the key of every problem.

use super::error::LineError;
use super::file::{AnchorFile, DropperFile, LineFile, SteadyArmFile, SupportSpringFile, WireFile};
use super::model::*;
use std::collections::BTreeMap;

/// Default element length of every wire (m), the contact-wire size of the seed.
pub const DEFAULT_ELEMENT_LENGTH: f64 = 0.25;
/// Shortest dropper the form-finding will accept (m).
pub const MIN_DROPPER_LENGTH: f64 = 0.05;
/// Shortest span (m): the mesher merges points closer than 1e-9 m, and nothing shorter is
/// a span of an overhead line.
pub const MIN_SPAN_LENGTH: f64 = 1.0;
/// Closest a dropper may be to another dropper or to a support of its span (m): every one
/// needs a node of its own.
pub const MIN_HARD_POINT_SPACING: f64 = 1e-3;
/// Most spans in a line (about 500 km of 50 m spans). The size limits of
/// [`super::SizeLimits`] refuse long lines much earlier; this bound only keeps the validator
/// itself from building an absurd span list (`count = 9223372036854775807`).
pub const MAX_SPANS: usize = 10_000;
/// Closest two wires of overlapping sections may come at a shared support (m).
pub const MIN_OVERLAP_CLEARANCE: f64 = 0.05;

struct Checker<'a> {
    file: &'a str,
}

impl Checker<'_> {
    fn err(&self, key: impl Into<String>, problem: impl Into<String>) -> LineError {
        LineError::Invalid {
            file: self.file.to_string(),
            key: key.into(),
            problem: problem.into(),
        }
    }

    fn positive(&self, key: &str, v: f64) -> Result<f64, LineError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be positive, got {v}")))
        }
    }

    fn non_negative(&self, key: &str, v: f64) -> Result<f64, LineError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be zero or positive, got {v}")))
        }
    }

    fn finite(&self, key: &str, v: f64) -> Result<f64, LineError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be a finite number, got {v}")))
        }
    }

    fn wire(&self, name: &str, w: &WireFile) -> Result<Wire, LineError> {
        let k = |f: &str| format!("wires.{name}.{f}");
        Ok(Wire {
            name: name.to_string(),
            mass_per_length: self.positive(&k("mass_per_length"), w.mass_per_length)?,
            axial_stiffness: self.positive(&k("axial_stiffness"), w.axial_stiffness)?,
            bending_stiffness: self.non_negative(&k("bending_stiffness"), w.bending_stiffness)?,
            tension: self.positive(&k("tension"), w.tension)?,
            element_length: self.positive(
                &k("element_length"),
                w.element_length.unwrap_or(DEFAULT_ELEMENT_LENGTH),
            )?,
        })
    }

    fn dropper(&self, name: &str, d: &DropperFile) -> Result<DropperType, LineError> {
        let k = |f: &str| format!("droppers.{name}.{f}");
        Ok(DropperType {
            name: name.to_string(),
            axial_stiffness: self.positive(&k("axial_stiffness"), d.axial_stiffness)?,
            mass_per_length: self.non_negative(&k("mass_per_length"), d.mass_per_length)?,
            clamp_mass_contact: self
                .non_negative(&k("clamp_mass_contact"), d.clamp_mass_contact)?,
            clamp_mass_messenger: self
                .non_negative(&k("clamp_mass_messenger"), d.clamp_mass_messenger)?,
        })
    }

    fn steady_arm(&self, key: &str, s: &SteadyArmFile) -> Result<SteadyArm, LineError> {
        Ok(SteadyArm {
            length: self.positive(&format!("{key}.length"), s.length)?,
            mass: self.non_negative(&format!("{key}.mass"), s.mass)?,
            axial_stiffness: self.positive(&format!("{key}.axial_stiffness"), s.axial_stiffness)?,
        })
    }

    fn spring(&self, key: &str, s: &SupportSpringFile) -> Result<SupportSpring, LineError> {
        Ok(SupportSpring {
            vertical_stiffness: self
                .positive(&format!("{key}.vertical_stiffness"), s.vertical_stiffness)?,
            lateral_stiffness: self
                .positive(&format!("{key}.lateral_stiffness"), s.lateral_stiffness)?,
            vertical_damping: self
                .non_negative(&format!("{key}.vertical_damping"), s.vertical_damping)?,
            lateral_damping: self
                .non_negative(&format!("{key}.lateral_damping"), s.lateral_damping)?,
        })
    }
}

fn lookup<'m, T>(
    c: &Checker,
    map: &'m BTreeMap<String, T>,
    key: &str,
    name: &str,
    what: &str,
) -> Result<&'m T, LineError> {
    map.get(name).ok_or_else(|| {
        c.err(
            key,
            format!(
                "unknown {what} `{name}` (defined: {})",
                map.keys().cloned().collect::<Vec<_>>().join(", ")
            ),
        )
    })
}

/// Validates a raw line file.
pub fn validate(raw: LineFile, file: &str) -> Result<Line, LineError> {
    let c = Checker { file };
    let gravity = c.positive("gravity", raw.gravity.unwrap_or(9.81))?;
    let contact_wire_height = c.finite("contact_wire_height", raw.contact_wire_height)?;

    let mut wires = BTreeMap::new();
    for (name, w) in &raw.wires {
        wires.insert(name.clone(), c.wire(name, w)?);
    }
    let mut dropper_types = BTreeMap::new();
    for (name, d) in &raw.droppers {
        dropper_types.insert(name.clone(), c.dropper(name, d)?);
    }

    // Span types.
    let mut span_types: BTreeMap<String, Span> = BTreeMap::new();
    for (name, st) in &raw.span_types {
        let k = |f: &str| format!("span_types.{name}.{f}");
        let length = c.positive(&k("length"), st.length)?;
        if length < MIN_SPAN_LENGTH {
            return Err(c.err(
                k("length"),
                format!("{length} m is shorter than the shortest span, {MIN_SPAN_LENGTH} m"),
            ));
        }
        if st.dropper_x.len() != st.pre_sag.len() {
            return Err(c.err(
                k("pre_sag"),
                format!(
                    "has {} values but dropper_x has {}",
                    st.pre_sag.len(),
                    st.dropper_x.len()
                ),
            ));
        }
        let kind = match (&st.dropper, st.dropper_x.is_empty()) {
            (Some(d), _) => {
                Some(lookup(&c, &dropper_types, &k("dropper"), d, "dropper type")?.clone())
            }
            (None, true) => None,
            (None, false) => return Err(c.err(k("dropper"), "missing: the span type has droppers")),
        };
        let mut droppers = Vec::new();
        let mut previous = 0.0;
        for (i, (&x, &sag)) in st.dropper_x.iter().zip(&st.pre_sag).enumerate() {
            let key = format!("{}[{i}]", k("dropper_x"));
            c.finite(&key, x)?;
            if x <= 0.0 || x >= length {
                return Err(c.err(
                    key,
                    format!(
                        "dropper {} at {x} m is outside its span (0, {length}) m",
                        i + 1
                    ),
                ));
            }
            if x < MIN_HARD_POINT_SPACING || x > length - MIN_HARD_POINT_SPACING {
                return Err(c.err(
                    key,
                    format!(
                        "dropper {} at {x} m is closer than {MIN_HARD_POINT_SPACING} m to a support",
                        i + 1
                    ),
                ));
            }
            if i > 0 && x < previous + MIN_HARD_POINT_SPACING {
                return Err(c.err(
                    key,
                    format!(
                        "dropper {} at {x} m is not at least {MIN_HARD_POINT_SPACING} m after dropper {i} at {previous} m",
                        i + 1
                    ),
                ));
            }
            previous = x;
            c.finite(&format!("{}[{i}]", k("pre_sag")), sag)?;
            droppers.push(DropperSpec {
                x_in_span: x,
                pre_sag: sag,
                kind: kind.clone().expect("checked above"),
            });
        }
        span_types.insert(name.clone(), Span { length, droppers });
    }

    // Spans and supports; the count is bounded before any span is built.
    let mut spans = Vec::new();
    for (i, s) in raw.spans.iter().enumerate() {
        let key = format!("spans[{i}].type");
        let st = lookup(&c, &span_types, &key, &s.span_type, "span type")?;
        let count = s.count.unwrap_or(1);
        if count == 0 {
            return Err(c.err(format!("spans[{i}].count"), "must be at least 1"));
        }
        if count > MAX_SPANS - spans.len() {
            return Err(c.err(
                format!("spans[{i}].count"),
                format!(
                    "{count} more spans after {} would exceed the limit of {MAX_SPANS} spans in a line",
                    spans.len()
                ),
            ));
        }
        spans.extend(std::iter::repeat_n(st.clone(), count));
    }
    if spans.is_empty() {
        return Err(c.err("spans", "the line has no spans"));
    }
    let n_supports = spans.len() + 1;
    let sup = &raw.supports;
    let encumbrance = sup
        .encumbrance
        .map(|e| c.positive("supports.encumbrance", e))
        .transpose()?;
    for (i, &s) in sup.stagger.iter().enumerate() {
        c.finite(&format!("supports.stagger[{i}]"), s)?;
    }
    let steady_arm = sup
        .steady_arm
        .as_ref()
        .map(|s| c.steady_arm("supports.steady_arm", s))
        .transpose()?;
    let messenger_support = sup
        .messenger_support
        .as_ref()
        .map(|s| c.spring("supports.messenger_support", s))
        .transpose()?;
    let mut x = 0.0;
    let mut supports: Vec<Support> = (0..n_supports)
        .map(|i| {
            let support = Support {
                x,
                encumbrance: encumbrance.unwrap_or(0.0),
                stagger: if sup.stagger.is_empty() {
                    0.0
                } else {
                    sup.stagger[i % sup.stagger.len()]
                },
                steady_arm: steady_arm.clone(),
                messenger_support: messenger_support.clone(),
            };
            if i < spans.len() {
                x += spans[i].length;
            }
            support
        })
        .collect();
    if !x.is_finite() {
        return Err(c.err(
            "spans",
            format!("the line is {x} m long: the span lengths must add up to a finite length"),
        ));
    }
    for (j, o) in sup.overrides.iter().enumerate() {
        let key = format!("supports.overrides[{j}]");
        if o.index >= n_supports {
            return Err(c.err(
                format!("{key}.index"),
                format!(
                    "support {} does not exist (the line has supports 0..={})",
                    o.index,
                    n_supports - 1
                ),
            ));
        }
        let s = &mut supports[o.index];
        if let Some(e) = o.encumbrance {
            s.encumbrance = c.positive(&format!("{key}.encumbrance"), e)?;
        }
        if let Some(st) = o.stagger {
            s.stagger = c.finite(&format!("{key}.stagger"), st)?;
        }
        if let Some(a) = &o.steady_arm {
            s.steady_arm = Some(c.steady_arm(&format!("{key}.steady_arm"), a)?);
        }
        if let Some(m) = &o.messenger_support {
            s.messenger_support = Some(c.spring(&format!("{key}.messenger_support"), m)?);
        }
    }

    // Sections.
    if raw.sections.is_empty() {
        return Err(c.err("sections", "the line has no tension sections"));
    }
    let mut sections = Vec::new();
    for (i, s) in raw.sections.iter().enumerate() {
        let k = |f: &str| format!("sections[{i}].{f}");
        if s.last_support >= n_supports {
            return Err(c.err(
                k("last_support"),
                format!(
                    "support {} does not exist (the line has supports 0..={})",
                    s.last_support,
                    n_supports - 1
                ),
            ));
        }
        if s.first_support >= s.last_support {
            return Err(c.err(
                k("first_support"),
                format!(
                    "section `{}` must start before it ends ({} >= {})",
                    s.name, s.first_support, s.last_support
                ),
            ));
        }
        let contact_wire = lookup(&c, &wires, &k("contact_wire"), &s.contact_wire, "wire")?.clone();
        let messenger_wire = s
            .messenger_wire
            .as_ref()
            .map(|m| lookup(&c, &wires, &k("messenger_wire"), m, "wire").cloned())
            .transpose()?;
        let mut at_supports: Vec<SectionAtSupport> = (s.first_support..=s.last_support)
            .map(|j| SectionAtSupport {
                lift: 0.0,
                stagger: supports[j].stagger,
            })
            .collect();
        for (j, o) in s.offsets.iter().enumerate() {
            let key = format!("sections[{i}].offsets[{j}]");
            if o.support < s.first_support || o.support > s.last_support {
                return Err(c.err(
                    format!("{key}.support"),
                    format!(
                        "support {} is outside section `{}` ({}..={})",
                        o.support, s.name, s.first_support, s.last_support
                    ),
                ));
            }
            let a = &mut at_supports[o.support - s.first_support];
            a.lift = c.finite(&format!("{key}.lift"), o.lift)?;
            if let Some(st) = o.stagger {
                a.stagger = c.finite(&format!("{key}.stagger"), st)?;
            }
        }
        let has_droppers =
            (s.first_support..s.last_support).any(|sp| !spans[sp].droppers.is_empty());
        if let Some(mw) = &messenger_wire {
            if encumbrance.is_none() && sup.overrides.iter().all(|o| o.encumbrance.is_none()) {
                return Err(c.err(
                    "supports.encumbrance",
                    format!("missing: section `{}` has a messenger wire", s.name),
                ));
            }
            // Unreachable pre-sag: estimate the messenger sag as a string carrying both wires.
            for sp in s.first_support..s.last_support {
                let span = &spans[sp];
                let clamps: f64 = span
                    .droppers
                    .iter()
                    .map(|d| d.kind.clamp_mass_contact + d.kind.clamp_mass_messenger)
                    .sum();
                let w = gravity
                    * (mw.mass_per_length + contact_wire.mass_per_length + clamps / span.length);
                for (n, d) in span.droppers.iter().enumerate() {
                    let xi = d.x_in_span;
                    let t = xi / span.length;
                    let e0 = supports[sp].encumbrance;
                    let e1 = supports[sp + 1].encumbrance;
                    let encumbrance_here = e0 + t * (e1 - e0);
                    let sag = w * xi * (span.length - xi) / (2.0 * mw.tension);
                    let length = encumbrance_here - sag + d.pre_sag;
                    if length < MIN_DROPPER_LENGTH {
                        return Err(c.err(
                            format!("span {sp} dropper {}", n + 1),
                            format!(
                                "pre-sag {} m is unreachable in section `{}`: the messenger sags about {sag:.3} m there, leaving a dropper of {length:.3} m (< {MIN_DROPPER_LENGTH} m)",
                                d.pre_sag, s.name
                            ),
                        ));
                    }
                }
            }
        } else if has_droppers {
            return Err(c.err(
                k("messenger_wire"),
                format!("missing: section `{}` has spans with droppers", s.name),
            ));
        }
        let stitch_wire = match &s.stitch_wire {
            None => None,
            Some(st) => {
                let key = format!("sections[{i}].stitch_wire");
                if messenger_wire.is_none() {
                    return Err(c.err(key, "a stitch wire needs a messenger wire"));
                }
                let wire = lookup(&c, &wires, &format!("{key}.wire"), &st.wire, "wire")?.clone();
                let length = c.positive(&format!("{key}.length"), st.length)?;
                let dname = st
                    .dropper
                    .as_ref()
                    .ok_or_else(|| c.err(format!("{key}.dropper"), "missing"))?;
                let dropper = lookup(
                    &c,
                    &dropper_types,
                    &format!("{key}.dropper"),
                    dname,
                    "dropper type",
                )?
                .clone();
                for (j, &o) in st.dropper_offsets.iter().enumerate() {
                    c.finite(&format!("{key}.dropper_offsets[{j}]"), o)?;
                    if o.abs() >= length / 2.0 {
                        return Err(c.err(
                            format!("{key}.dropper_offsets[{j}]"),
                            format!(
                                "stitch dropper at {o} m is outside the stitch wire (±{} m)",
                                length / 2.0
                            ),
                        ));
                    }
                }
                Some(StitchWire {
                    wire,
                    length,
                    dropper,
                    dropper_offsets: st.dropper_offsets.clone(),
                })
            }
        };
        if s.start_anchor == AnchorFile::BalanceWeight && s.end_anchor == AnchorFile::BalanceWeight
        {
            return Err(c.err(
                k("end_anchor"),
                format!(
                    "section `{}` has balance weights at both ends: make one end \"fixed\", otherwise nothing holds the section along x",
                    s.name
                ),
            ));
        }
        let anchor = |a: AnchorFile| match a {
            AnchorFile::Fixed => Anchor::Fixed,
            AnchorFile::BalanceWeight => Anchor::BalanceWeight,
        };
        sections.push(Section {
            name: s.name.clone(),
            first_support: s.first_support,
            last_support: s.last_support,
            contact_wire,
            messenger_wire,
            stitch_wire,
            start_anchor: anchor(s.start_anchor),
            end_anchor: anchor(s.end_anchor),
            at_supports,
        });
    }
    // Sections in order along x; consecutive ones must overlap by at least one span.
    for i in 1..sections.len() {
        let (a, b) = (&sections[i - 1], &sections[i]);
        if b.first_support <= a.first_support || b.last_support <= a.last_support {
            return Err(c.err(
                format!("sections[{i}].first_support"),
                format!(
                    "section `{}` must start and end after section `{}`",
                    b.name, a.name
                ),
            ));
        }
        if b.first_support >= a.last_support {
            return Err(c.err(
                format!("sections[{i}].first_support"),
                format!(
                    "sections `{}` (supports {}..={}) and `{}` (supports {}..={}) do not overlap: an overlap needs at least one shared span",
                    a.name, a.first_support, a.last_support, b.name, b.first_support, b.last_support
                ),
            ));
        }
        for sup_index in b.first_support..=a.last_support {
            let (pa, pb) = (
                a.at_support(sup_index).unwrap(),
                b.at_support(sup_index).unwrap(),
            );
            let clearance =
                ((pa.stagger - pb.stagger).powi(2) + (pa.lift - pb.lift).powi(2)).sqrt();
            if clearance < MIN_OVERLAP_CLEARANCE {
                return Err(c.err(
                    format!("sections[{i}].offsets"),
                    format!(
                        "the contact wires of sections `{}` and `{}` coincide at support {sup_index} ({clearance:.3} m apart, need {MIN_OVERLAP_CLEARANCE} m): give one a lift or a different stagger",
                        a.name, b.name
                    ),
                ));
            }
        }
    }
    for sp in 0..spans.len() {
        if !sections
            .iter()
            .any(|s| s.first_support <= sp && sp < s.last_support)
        {
            return Err(c.err(
                "sections",
                format!("span {sp} is not covered by any section"),
            ));
        }
    }
    for (i, s) in sections.iter().enumerate() {
        for (j, support) in supports
            .iter()
            .enumerate()
            .take(s.last_support)
            .skip(s.first_support + 1)
        {
            if support.steady_arm.is_none() {
                return Err(c.err(
                    format!("sections[{i}]"),
                    format!("support {j} inside section `{}` has no steady arm (set supports.steady_arm)", s.name),
                ));
            }
        }
    }
    let defaults = SizeLimits::default();
    let max_unknowns = raw.limits.max_unknowns.unwrap_or(defaults.max_unknowns);
    if max_unknowns == 0 {
        return Err(c.err("limits.max_unknowns", "must be at least 1"));
    }
    let limits = SizeLimits {
        max_unknowns,
        max_memory_gib: c.positive(
            "limits.max_memory_gib",
            raw.limits.max_memory_gib.unwrap_or(defaults.max_memory_gib),
        )?,
    };
    Ok(Line {
        name: raw.name,
        origin: file.to_string(),
        gravity,
        contact_wire_height,
        form_finding: raw.form_finding.unwrap_or(true),
        supports,
        spans,
        sections,
        limits,
    })
}
