//! Placeholder: the viewer test is added in the next commit.
