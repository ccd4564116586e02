//! The shipped models, embedded so that the CLI and the web app need no files.

/// A preset: its name (as on the command line) and its TOML text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    pub name: &'static str,
    pub description: &'static str,
    pub toml: &'static str,
}

/// Table I of NACA TN 3849 as printed (with the unit reading and s/l = .125 of PHYSICS.md §3).
pub const TN3849: Preset = Preset {
    name: "tn3849",
    description: "NACA TN 3849 Table I, literal",
    toml: include_str!("../assets/presets/tn3849.toml"),
};

/// The same with the authors' inertia: l_cg/l = 0.465, k/l = 0.575 (PHYSICS.md §14).
pub const TN3849_AUTHORS: Preset = Preset {
    name: "tn3849-authors",
    description: "NACA TN 3849 Table I with l_cg/l = 0.465, k/l = 0.575",
    toml: include_str!("../assets/presets/tn3849-authors.toml"),
};

/// Every preset, the default first.
pub const ALL: [Preset; 2] = [TN3849, TN3849_AUTHORS];

/// An example model with structural tables (the blades' and fuselage's mass and EI), from
/// which the component modes are computed (PHYSICS.md §18): Table I's model with EI assumed.
pub const STRUCTURE_EXAMPLE: &str = include_str!("../assets/examples/tn3849-structure.toml");

/// Looks a preset up by name.
pub fn find(name: &str) -> Option<Preset> {
    ALL.into_iter().find(|p| p.name == name)
}
