pub mod episode;
pub mod fake_openai;
pub mod worlds;
