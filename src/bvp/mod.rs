//! A collocation boundary-value-problem solver (3-stage Lobatto IIIa), placeholder.
