//! Single-row Arrow struct building and checked reading.
//!
//! Every EyeRAC message is one row of an Arrow `Struct`. Operators see no dora
//! metadata, so all fields a consumer needs travel inside that row. This module
//! is the only place that knows how Rust values become Arrow columns; readers
//! check types, nulls and lengths and report a [`SchemaError`] instead of
//! panicking on foreign or truncated data.

use std::sync::Arc;

use arrow_array::{Array, ArrayRef, BooleanArray, Float32Array, Float64Array, LargeBinaryArray, LargeListArray, StringArray, StructArray, UInt32Array, UInt64Array, new_null_array};
use arrow_buffer::{Buffer, NullBuffer, OffsetBuffer, ScalarBuffer};
use arrow_schema::{DataType, Field, Fields};

/// Why an Arrow array could not be read as an EyeRAC message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SchemaError {
    #[error("expected a Struct array, got {0}")]
    NotStruct(String),
    #[error("expected exactly one row, got {0}")]
    RowCount(usize),
    #[error("missing field `{0}`")]
    Missing(String),
    #[error("field `{field}` has type {actual}, expected {expected}")]
    WrongType { field: String, expected: String, actual: String },
    #[error("field `{0}` is null but required")]
    Null(String),
    #[error("field `{field}`: {reason}")]
    Invalid { field: String, reason: String },
}

/// Builder for one struct row: a list of named, typed columns of length 1.
#[derive(Default)]
pub struct Row {
    fields: Vec<Field>,
    columns: Vec<ArrayRef>,
}

fn one_list(values: ArrayRef) -> ArrayRef {
    let field = Arc::new(Field::new("item", values.data_type().clone(), true));
    let offsets = OffsetBuffer::from_lengths([values.len()]);
    Arc::new(LargeListArray::new(field, offsets, values, None))
}

impl Row {
    pub fn new() -> Self {
        Self::default()
    }

    fn push(mut self, name: &str, column: ArrayRef) -> Self {
        // Every field is declared nullable, as dora's registry does by default.
        self.fields.push(Field::new(name, column.data_type().clone(), true));
        self.columns.push(column);
        self
    }

    pub fn u32(self, name: &str, v: u32) -> Self {
        self.push(name, Arc::new(UInt32Array::from(vec![v])))
    }
    pub fn u64(self, name: &str, v: u64) -> Self {
        self.push(name, Arc::new(UInt64Array::from(vec![v])))
    }
    pub fn f32(self, name: &str, v: f32) -> Self {
        self.push(name, Arc::new(Float32Array::from(vec![v])))
    }
    pub fn f64(self, name: &str, v: f64) -> Self {
        self.push(name, Arc::new(Float64Array::from(vec![v])))
    }
    pub fn bool(self, name: &str, v: bool) -> Self {
        self.push(name, Arc::new(BooleanArray::from(vec![v])))
    }
    pub fn str(self, name: &str, v: &str) -> Self {
        self.push(name, Arc::new(StringArray::from(vec![v])))
    }
    /// A binary blob, wrapped without copying the buffer.
    pub fn bytes(self, name: &str, v: &Buffer) -> Self {
        let offsets = OffsetBuffer::from_lengths([v.len()]);
        self.push(name, Arc::new(LargeBinaryArray::new(offsets, v.clone(), None)))
    }
    pub fn strs(self, name: &str, v: &[String]) -> Self {
        let values: ArrayRef = Arc::new(StringArray::from_iter_values(v));
        self.push(name, one_list(values))
    }
    pub fn f64s(self, name: &str, v: &[f64]) -> Self {
        let values: ArrayRef = Arc::new(Float64Array::from(v.to_vec()));
        self.push(name, one_list(values))
    }
    pub fn u32s(self, name: &str, v: &[u32]) -> Self {
        let values: ArrayRef = Arc::new(UInt32Array::from(v.to_vec()));
        self.push(name, one_list(values))
    }
    pub fn child<T: Nested>(self, name: &str, v: &T) -> Self {
        self.push(name, Arc::new(v.to_row().finish()))
    }
    /// A nullable nested struct; `None` is a null of the same type.
    pub fn opt_child<T: Nested>(self, name: &str, v: Option<&T>) -> Self {
        let column: ArrayRef = match v {
            Some(v) => Arc::new(v.to_row().finish()),
            None => new_null_array(&T::data_type(), 1),
        };
        self.push(name, column)
    }
    /// A list of nested structs (may be empty).
    pub fn children<T: Nested>(self, name: &str, v: &[T]) -> Self {
        let values: ArrayRef = if v.is_empty() {
            arrow_array::new_empty_array(&T::data_type())
        } else {
            let rows: Vec<StructArray> = v.iter().map(|x| x.to_row().finish()).collect();
            let refs: Vec<&dyn Array> = rows.iter().map(|r| r as &dyn Array).collect();
            arrow_select::concat::concat(&refs).expect("rows of one Nested type share a type")
        };
        self.push(name, one_list(values))
    }

    pub fn finish(self) -> StructArray {
        StructArray::new(Fields::from(self.fields), self.columns, None)
    }
}

/// A struct that is carried inside messages (boxes, poses, intrinsics…).
pub trait Nested: Sized + Default {
    fn to_row(&self) -> Row;
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError>;
    /// The Arrow type, derived from the builder so it cannot drift from it.
    fn data_type() -> DataType {
        Self::default().to_row().finish().data_type().clone()
    }
}

/// A top-level message: one Arrow struct row, named by its dora type URN.
pub trait Message: Nested {
    /// The dora type URN declared in `types/eyerac/v1.yml`.
    const URN: &'static str;

    fn to_arrow(&self) -> ArrayRef {
        Arc::new(self.to_row().finish())
    }

    fn from_arrow(array: &dyn Array) -> Result<Self, SchemaError> {
        let s = array.as_any().downcast_ref::<StructArray>().ok_or_else(|| SchemaError::NotStruct(array.data_type().to_string()))?;
        if s.len() != 1 {
            return Err(SchemaError::RowCount(s.len()));
        }
        Self::from_reader(&Reader { s, row: 0, path: String::new() })
    }
}

/// Checked access to the fields of one struct row.
pub struct Reader<'a> {
    s: &'a StructArray,
    row: usize,
    path: String,
}

macro_rules! scalar {
    ($name:ident, $ty:ty, $arr:ty) => {
        pub fn $name(&self, name: &str) -> Result<$ty, SchemaError> {
            let (a, path) = self.column::<$arr>(name, stringify!($arr))?;
            Ok(a.value(self.row_of(a, &path)?))
        }
    };
}

impl<'a> Reader<'a> {
    fn path_of(&self, name: &str) -> String {
        if self.path.is_empty() { name.to_string() } else { format!("{}.{name}", self.path) }
    }

    fn raw(&self, name: &str) -> Result<(&'a ArrayRef, String), SchemaError> {
        let path = self.path_of(name);
        let col = self.s.column_by_name(name).ok_or_else(|| SchemaError::Missing(path.clone()))?;
        Ok((col, path))
    }

    fn column<T: 'static>(&self, name: &str, expected: &str) -> Result<(&'a T, String), SchemaError> {
        let (col, path) = self.raw(name)?;
        let a = col.as_any().downcast_ref::<T>().ok_or_else(|| SchemaError::WrongType {
            field: path.clone(),
            expected: expected.trim_end_matches("Array").to_string(),
            actual: col.data_type().to_string(),
        })?;
        Ok((a, path))
    }

    fn row_of(&self, a: &dyn Array, path: &str) -> Result<usize, SchemaError> {
        if self.row >= a.len() {
            return Err(SchemaError::Invalid { field: path.to_string(), reason: "column shorter than its struct".into() });
        }
        if a.is_null(self.row) {
            return Err(SchemaError::Null(path.to_string()));
        }
        Ok(self.row)
    }

    scalar!(u32, u32, UInt32Array);
    scalar!(u64, u64, UInt64Array);
    scalar!(f32, f32, Float32Array);
    scalar!(f64, f64, Float64Array);
    scalar!(bool, bool, BooleanArray);

    pub fn str(&self, name: &str) -> Result<String, SchemaError> {
        let (a, path) = self.column::<StringArray>(name, "Utf8")?;
        Ok(a.value(self.row_of(a, &path)?).to_string())
    }

    /// A binary blob as a zero-copy slice of the Arrow buffer.
    pub fn bytes(&self, name: &str) -> Result<Buffer, SchemaError> {
        let (a, path) = self.column::<LargeBinaryArray>(name, "LargeBinary")?;
        let row = self.row_of(a, &path)?;
        let offsets = a.value_offsets();
        let (start, end) = (offsets[row] as usize, offsets[row + 1] as usize);
        Ok(a.values().slice_with_length(start, end - start))
    }

    fn list(&self, name: &str) -> Result<(ArrayRef, String), SchemaError> {
        let (a, path) = self.column::<LargeListArray>(name, "LargeList")?;
        let row = self.row_of(a, &path)?;
        Ok((a.value(row), path))
    }

    pub fn strs(&self, name: &str) -> Result<Vec<String>, SchemaError> {
        let (values, path) = self.list(name)?;
        let a = downcast::<StringArray>(&values, &path, "Utf8")?;
        (0..a.len()).map(|i| if a.is_null(i) { Err(SchemaError::Null(format!("{path}[{i}]"))) } else { Ok(a.value(i).to_string()) }).collect()
    }

    pub fn f64s(&self, name: &str) -> Result<Vec<f64>, SchemaError> {
        let (values, path) = self.list(name)?;
        let a = downcast::<Float64Array>(&values, &path, "Float64")?;
        non_null_values(a, &path)
    }

    pub fn u32s(&self, name: &str) -> Result<Vec<u32>, SchemaError> {
        let (values, path) = self.list(name)?;
        let a = downcast::<UInt32Array>(&values, &path, "UInt32")?;
        non_null_values(a, &path)
    }

    pub fn child<T: Nested>(&self, name: &str) -> Result<T, SchemaError> {
        let (a, path) = self.column::<StructArray>(name, "Struct")?;
        let row = self.row_of(a, &path)?;
        T::from_reader(&Reader { s: a, row, path })
    }

    pub fn opt_child<T: Nested>(&self, name: &str) -> Result<Option<T>, SchemaError> {
        let (a, path) = self.column::<StructArray>(name, "Struct")?;
        if self.row < a.len() && a.is_null(self.row) {
            return Ok(None);
        }
        let row = self.row_of(a, &path)?;
        T::from_reader(&Reader { s: a, row, path }).map(Some)
    }

    pub fn children<T: Nested>(&self, name: &str) -> Result<Vec<T>, SchemaError> {
        let (values, path) = self.list(name)?;
        let s = downcast::<StructArray>(&values, &path, "Struct")?;
        (0..s.len())
            .map(|row| {
                if s.is_null(row) {
                    return Err(SchemaError::Null(format!("{path}[{row}]")));
                }
                T::from_reader(&Reader { s, row, path: format!("{path}[{row}]") })
            })
            .collect()
    }
}

fn downcast<'a, T: 'static>(a: &'a ArrayRef, path: &str, expected: &str) -> Result<&'a T, SchemaError> {
    a.as_any().downcast_ref::<T>().ok_or_else(|| SchemaError::WrongType { field: format!("{path}[]"), expected: expected.to_string(), actual: a.data_type().to_string() })
}

fn non_null_values<T: arrow_array::ArrowPrimitiveType>(a: &arrow_array::PrimitiveArray<T>, path: &str) -> Result<Vec<T::Native>, SchemaError> {
    if let Some(nulls) = a.nulls().filter(|n: &&NullBuffer| n.null_count() > 0) {
        let i = (0..nulls.len()).find(|&i| nulls.is_null(i)).unwrap_or(0);
        return Err(SchemaError::Null(format!("{path}[{i}]")));
    }
    let values: &ScalarBuffer<T::Native> = a.values();
    Ok(values.to_vec())
}
