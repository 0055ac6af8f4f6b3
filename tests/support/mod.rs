pub mod fake_openai;
pub mod episode;
pub mod worlds;
