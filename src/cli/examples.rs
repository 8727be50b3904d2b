//! The EXAMPLES section of each command's `--help` (and of its manual page). Every line is a
//! command that works as written from the repository's root (`tests/it/cli_conventions.rs` runs
//! the ones that need no GPU).

/// `rprpr --help`.
pub const RPRPR: &str = "\
Examples:
  rprpr                                        open the window
  rprpr presets                                list the preset scenes
  rprpr fk --l1 0.9 --l2 0.5                   the six solutions at one joint point
  rprpr record --preset encircle-lambda-pi -o loop.gif
  rprpr completions bash > ~/.local/share/bash-completion/completions/rprpr
  rprpr man | man -l -";

/// `rprpr fk --help`.
pub const FK: &str = "\
Examples:
  rprpr fk --l1 0.9 --l2 0.5
  rprpr fk --l1 0.9 --l2 0.5 --json
  rprpr fk --l1 0.9 --l2 0.5 --csv > solutions.csv
  echo '{\"l1\": 1.0, \"l2\": 0.7}' | rprpr fk --batch
  echo '{\"l1\": 1.0, \"l2\": 0.7}' | rprpr fk --batch --csv";

/// `rprpr ik --help`.
pub const IK: &str = "\
Examples:
  rprpr ik --y 0.3 --phi 0.7
  rprpr ik --y -0.3 --phi 0.7 --json";

/// `rprpr singular --help`.
pub const SINGULAR: &str = "\
Examples:
  rprpr singular
  rprpr --design -1,-0.2,0.6,0.5 singular --json
  rprpr singular --curves 720 --csv > curves.csv";

/// `rprpr track --help`.
pub const TRACK: &str = "\
Examples:
  rprpr track --loop examples/loop_u.csv
  rprpr track --loop examples/loop_u.csv --json
  rprpr track --loop examples/loop_u.csv --csv > along.csv";

/// `rprpr field --help`.
pub const FIELD: &str = "\
Examples:
  rprpr field --view 0,2,0,2 --size 1000x1000
  rprpr field --view 0,2,0,2 --size 500x500 -o field.png --csv";

/// `rprpr design-map --help`.
pub const DESIGN_MAP: &str = "\
Examples:
  rprpr design-map -o map.png
  rprpr --design 0.4,-0.2,0.6,0.5 design-map --bare -o map.png --json";

/// `rprpr simulate --help`.
pub const SIMULATE: &str = "\
Examples:
  rprpr simulate --preset singular-transition
  rprpr simulate --preset singular-transition --csv > samples.csv
  rprpr simulate my-scene.toml --duration 5 --json";

/// `rprpr window --help`.
pub const WINDOW: &str = "\
Examples:
  rprpr window --preset encircle-lambda-pi --play
  rprpr window my-scene.toml
  rprpr window --preset crossing --record crossing.gif --record-seconds 5";

/// `rprpr render --help`.
pub const RENDER: &str = "\
Examples:
  rprpr render -o frame.png
  rprpr render --preset crossing --panel joint,task -o panels.png --size 1200x600
  rprpr render my-scene.toml --time 2.5 -o at-2.5s.png
  rprpr render --preset encircle-lambda-pi --frame 90 -o frame90.png";

/// `rprpr record --help`.
pub const RECORD: &str = "\
Examples:
  rprpr record --preset encircle-lambda-pi -o loop.gif
  rprpr record my-scene.toml -o movie.mp4 --size 1920x1080 --fps 60
  rprpr record --preset crossing --panel robot,joint -o frames/ -q";

/// `rprpr plan --help`.
pub const PLAN: &str = "\
Examples:
  rprpr plan --l1 1.0 --l2 0.45 --from 1 --to 4 -o plan.toml --loop-csv plan.csv
  rprpr plan --l1 1.2 --l2 0.5 --from 1 --to 2 --via cross --json";

/// `rprpr presets --help`.
pub const PRESETS: &str = "\
Examples:
  rprpr presets
  rprpr presets crossing --toml > my-scene.toml";

/// `rprpr link --help`.
pub const LINK: &str = "\
Examples:
  rprpr link --preset crossing
  rprpr link my-scene.toml --base https://example.org/rprpr/index.html";

/// `rprpr completions --help`.
pub const COMPLETIONS: &str = "\
Examples:
  rprpr completions bash > ~/.local/share/bash-completion/completions/rprpr
  rprpr completions zsh > ~/.zfunc/_rprpr
  rprpr completions fish > ~/.config/fish/completions/rprpr.fish";

/// `rprpr man --help`.
pub const MAN: &str = "\
Examples:
  rprpr man | man -l -
  rprpr man -o /usr/local/share/man/man1";
