//! One deterministic share of a study's cases, for batch systems that run a study as N
//! independent jobs (`tractive sweep STUDY --shard I/N`): share I of N takes the cases whose
//! number leaves the remainder I − 1 when divided by N, so that the shares are as even as they
//! can be and a dimension whose cases grow slower along it spreads over every share. Joining
//! the shares again is [`super::StudyTable::merge`].

use super::Study;
use std::fmt;
use std::str::FromStr;

/// Share `index` of `count` (both from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which share, from 1 to `count`.
    pub index: usize,
    /// Into how many shares the study is cut.
    pub count: usize,
}

/// A shard spec that is not `I/N` with 1 ≤ I ≤ N.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{spec}: {rule}")]
pub struct ShardError {
    /// The spec as given.
    pub spec: String,
    /// The rule it breaks.
    pub rule: String,
}

impl FromStr for Shard {
    type Err = ShardError;

    /// Read `I/N`, e.g. `2/3`.
    fn from_str(spec: &str) -> Result<Shard, ShardError> {
        let fail = |rule: &str| ShardError {
            spec: spec.to_string(),
            rule: rule.to_string(),
        };
        let (index, count) = spec
            .split_once('/')
            .ok_or_else(|| fail("must be I/N, share I of N, e.g. 2/3"))?;
        let number = |text: &str, what: &str| {
            text.trim()
                .parse::<usize>()
                .map_err(|_| fail(&format!("{what} must be a whole number, got `{text}`")))
        };
        let (index, count) = (number(index, "I")?, number(count, "N")?);
        if count == 0 {
            return Err(fail("N must be at least 1"));
        }
        if index == 0 || index > count {
            return Err(fail(&format!(
                "I must be from 1 to N = {count}, got {index}"
            )));
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// Whether the case numbered `number` (from 1) belongs to this share.
    pub fn holds(&self, number: usize) -> bool {
        (number + self.count - 1) % self.count == self.index - 1
    }
}

impl Study {
    /// The same study with only the cases of `shard`, each keeping its number.
    pub fn shard(&self, shard: Shard) -> Study {
        Study {
            cases: self
                .cases
                .iter()
                .filter(|case| shard.holds(case.number))
                .cloned()
                .collect(),
            ..self.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_case_is_in_exactly_one_share() {
        for count in 1..6 {
            for number in 1..20 {
                let holders = (1..=count)
                    .filter(|&index| Shard { index, count }.holds(number))
                    .count();
                assert_eq!(holders, 1, "case {number} of {count} shares");
            }
        }
    }

    #[test]
    fn shares_take_every_nth_case() {
        let shard: Shard = "2/3".parse().unwrap();
        let held: Vec<usize> = (1..=9).filter(|&n| shard.holds(n)).collect();
        assert_eq!(held, [2, 5, 8]);
    }

    #[test]
    fn a_bad_spec_names_itself_and_the_rule() {
        let message = |spec: &str| spec.parse::<Shard>().unwrap_err().to_string();
        assert_eq!(message("0/3"), "0/3: I must be from 1 to N = 3, got 0");
        assert_eq!(message("4/3"), "4/3: I must be from 1 to N = 3, got 4");
        assert_eq!(message("x"), "x: must be I/N, share I of N, e.g. 2/3");
        assert_eq!(message("1/x"), "1/x: N must be a whole number, got `x`");
        assert_eq!(message("1/0"), "1/0: N must be at least 1");
    }
}
