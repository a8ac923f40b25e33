//! `--preset` and `--without`: the options that choose the parameters a command segments
//! with, for `meshseg segment`, `meshseg batch` and the workspace's developer tasks (`cargo
//! xtask bench-psb`, `ablate`, `robust`), which take them from here.

use meshseg::{Extension, Params, Preset, PresetError};

/// `--preset` and `--without`: the parameters a command segments with.
#[derive(clap::Args, Clone, Debug)]
pub struct Method {
    /// Parameter preset.
    #[arg(long, default_value = "default", value_parser = preset_parser())]
    pub preset: Preset,
    /// Switch off these extensions of the default preset, comma-separated (an ablation; each
    /// is described in `meshseg::Extension`).
    #[arg(
        long,
        value_name = "NAME,...",
        value_delimiter = ',',
        value_parser = extension_parser()
    )]
    pub without: Vec<Extension>,
}

/// Parses a [`Preset`] by name, listing the presets in `--help` and in errors.
pub fn preset_parser() -> impl clap::builder::TypedValueParser<Value = Preset> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser as _};
    PossibleValuesParser::new(
        Preset::ALL
            .iter()
            .map(|p| PossibleValue::new(p.name()).help(p.help())),
    )
    .try_map(|s| s.parse::<Preset>())
}

/// Parses an [`Extension`] by name, listing the names in `--help` and in errors.
pub fn extension_parser() -> impl clap::builder::TypedValueParser<Value = Extension> {
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(Extension::ALL.iter().map(|e| e.name()))
        .try_map(|s| s.parse::<Extension>())
}

impl Method {
    /// The preset's parameters with the extensions of `--without` switched off. The paper
    /// preset has none to switch off, so `--without` is refused with it.
    ///
    /// # Errors
    /// [`PresetError::PaperHasNoExtensions`].
    pub fn params(&self) -> Result<Params, PresetError> {
        self.preset.params_without(&self.without)
    }

    /// The name in reports: the preset's, then `without` and the extensions switched off
    /// (`default without refine,tilt`).
    pub fn name(&self) -> String {
        self.preset.label(&self.without)
    }
}
