#!/usr/bin/env python3
"""Writes the malformed-input corpus and expected_errors.txt (file|line|message).

Run from this folder; the files are committed, this script documents how the
binary ones were made. Every file here must be listed in expected_errors.txt:
the test fails on an unlisted one.
"""
import struct

cases = []

def case(name, content, line, message):
    data = content.encode('latin-1') if isinstance(content, str) else content
    with open(name, 'wb') as f:
        f.write(data)
    cases.append((name, line, message))

# OFF and nOFF
case('off_empty.off', '', 0, 'the file is empty or holds only comments')
case('off_only_comments.off', '# nothing here\n\n   # still nothing\n', 0, 'the file is empty or holds only comments')
case('off_missing_header.off', '1.0 2.0 3.0\n4 5 6\n', 1, "expected the header 'OFF' or 'nOFF', found '1.0'")
case('off_bad_header.off', 'OFX\n1 0 0\n0 0 0\n', 1, "expected the header 'OFF' or 'nOFF', found 'OFX'")
case('off_missing_counts.off', 'OFF\n', 1, 'the file ends before the vertex and face counts')
case('off_counts_wrong_arity.off', 'OFF\n3\n0 0 0\n', 2, 'expected the vertex, face and edge counts, found 1 number')
case('off_non_numeric_count.off', 'OFF\nabc 0 0\n', 2, "expected the vertex count (a whole number), found 'abc'")
case('off_fractional_count.off', 'OFF\n2.5 0 0\n', 2, "expected the vertex count (a whole number), found '2.5'")
case('off_negative_count.off', 'OFF\n-5 0 0\n', 2, "the vertex count must not be negative, found '-5'")
case('off_zero_vertices.off', 'OFF\n0 0 0\n', 2, 'the header announces no vertices')
case('off_count_too_large.off', 'OFF\n99999999999999 0 0\n0 0 0\n', 2,
     'the vertex count 99999999999999 is too large (at most 4294967295)')
case('off_absurd_count.off', 'OFF\n4000000000 0 0\n0 0 0\n', 3,
     'the header announces 4000000000 vertices, the file ends after 1')
case('off_count_lies_fewer_rows.off', 'OFF\n3 0 0\n0 0 0\n1 1 1\n', 4,
     'the header announces 3 vertices, the file ends after 2')
case('off_count_lies_more_rows.off', 'OFF\n2 0 0\n0 0 0\n1 1 1\n2 2 2\n', 5,
     'more rows than the 2 vertices the header announces')
case('off_nan.off', 'OFF\n2 0 0\n0 0 0\n1 nan 1\n', 4, "coordinate 'nan' is not finite")
case('off_inf.off', 'OFF\n2 0 0\n-inf 0 0\n1 1 1\n', 3, "coordinate '-inf' is not finite")
case('off_overflow.off', 'OFF\n2 0 0\n0 0 0\n1 1e400 1\n', 4, "coordinate '1e400' overflows a double")
case('off_non_numeric.off', 'OFF\n2 0 0\n0 0 0\n1 2 abc\n', 4, "expected a number, found 'abc'")
case('off_comma_decimal.off', 'OFF\n1 0 0\n0,5 1 2\n', 3, "expected a number, found '0,5'")
case('off_ragged.off', 'OFF\n3 0 0\n0 0 0\n1 1\n2 2 2\n', 4,
     'expected 3 coordinates as on the first vertex row (line 3), found 2')
case('off_face_index_out_of_range.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n', 6,
     'vertex index 7 is out of range: the file has 3 vertices')
case('off_face_too_short.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n', 6,
     'the face announces 3 vertices, the row lists 2')
case('off_face_empty.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0\n', 6, 'a face needs at least one vertex')
case('off_faces_cut_short.off', 'OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n', 6,
     'the header announces 2 faces, the file ends after 1')
case('off_binary_junk.off', b'\x7fELF\x02\x01\x01\x00\x00\x00\n\x00\x03\x00>\x00', 1,
     "expected the header 'OFF' or 'nOFF', found '\\x7FELF\\x02\\x01\\x01\\x00\\x00\\x00'")
case('off_binary_rows.off', b'OFF\n2 0 0\n\x00\x01\xfe 0 0\n1 1 1\n', 3, "expected a number, found '\\x00\\x01\\xFE'")
case('noff_missing_dimension.off', 'nOFF\n', 1, 'the file ends before the dimension')
case('noff_zero_dimension.off', 'nOFF\n0 3 0 0\n', 2, 'the dimension must be positive, found 0')
case('noff_negative_dimension.off', 'nOFF\n-2 3 0 0\n', 2, "the dimension must not be negative, found '-2'")
case('noff_non_numeric_dimension.off', 'nOFF\nfive 3 0 0\n', 2,
     "expected the dimension (a whole number), found 'five'")

# Plain text and CSV
case('txt_empty.txt', '', 0, 'the file is empty or holds only comments')
case('txt_header_only.csv', 'x,y,z\n', 0, 'the file holds a header row but no points')
case('txt_ragged.csv', '1,2,3\n4,5\n', 2, 'expected 3 coordinates as on the first row (line 1), found 2')
case('txt_nan.csv', 'x,y\n1,2\nNaN,3\n', 3, "coordinate 'NaN' is not finite")
case('txt_non_numeric.txt', '1 2 3\n4 five 6\n', 2, "expected a number, found 'five'")
case('txt_binary_junk.xyz', b'\x00\x01\x02 \x03\n1 2 3\n', 1, "expected a number, found '\\x00\\x01\\x02'")

# CGAL's XYZ points (.xyz, .pwn): 3 or 6 numbers a row
case('xyz_four_columns.xyz', '0 0 0 1\n1 0 0 1\n', 1,
     "expected 3 numbers a row (x y z) or 6 (x y z nx ny nz), as in CGAL's .xyz and .pwn files, found 4: "
     "points of another dimension go in a .txt, .csv or .tsv file")
case('xyz_ragged.pwn', '0 0 0 0 0 1\n1 0 0\n', 2, 'expected 6 numbers as on the first row (line 1), found 3')
case('xyz_count_only.xyz', '# a count, no points\n12\n', 0, 'the file holds a point count but no points')
case('xyz_fractional_count.xyz', '2.5\n0 0 0\n', 1, "expected a point count (a whole number), found '2.5'")

# PLY
def ply(header_lines, body=b''):
    return ('\n'.join(['ply'] + header_lines + ['end_header']) + '\n').encode() + body

xyz = ['element vertex 3', 'property float x', 'property float y', 'property float z']
case('ply_empty.ply', '', 0, 'the file is empty')
case('ply_bad_magic.ply', 'plx\nformat ascii 1.0\nend_header\n', 1, "expected 'ply' alone on the first line")
case('ply_bad_format.ply', ply(['format ascii2 1.0'] + xyz), 2, "unknown PLY format 'ascii2'")
case('ply_no_end_header.ply', 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n', 4,
     "the file ends before 'end_header'")
case('ply_unknown_type.ply', ply(['format ascii 1.0', 'element vertex 1', 'property float128 x']), 4,
     "unknown PLY type 'float128'")
case('ply_property_before_element.ply', ply(['format ascii 1.0', 'property float x']), 3,
     'a property comes before any element')
case('ply_no_vertex_element.ply', ply(['format ascii 1.0', 'element face 0',
                                       'property list uchar int vertex_indices']), 0,
     "the header declares no 'vertex' element")
case('ply_missing_z.ply', ply(['format ascii 1.0', 'element vertex 1', 'property float x', 'property float y'],
                              b'0 0\n'), 0, "the vertex element has no property 'z'")
case('ply_absurd_count.ply', ply(['format binary_little_endian 1.0', 'element vertex 4000000000',
                                  'property float x', 'property float y', 'property float z'], b'\0' * 12), 0,
     'the header announces 4000000000 vertices, more than the 12 bytes after the header can hold')
case('ply_truncated_ascii.ply', ply(['format ascii 1.0'] + xyz,
                                    b'0.000000000 0.000000000 0.000000000\n1.000000000 0.000000000 0.000000000\n'), 0,
     "the file ends after 2 of the 3 'vertex' rows the header announces")
# Found by fuzzing: CGAL's reader reads values across line ends, so a short
# row shifted the rest and a face came out empty.
case('ply_ragged_ascii.ply', ply(['format ascii 1.0'] + xyz + ['element face 1',
                                                               'property list uchar int vertex_indices'],
                                 b'0 0 0\n1e0 0\n0 1 0\n3 0 \xd1 2\n'), 11,
     "a 'vertex' row has 2 values, too few for its properties")
case('ply_face_empty.ply', ply(['format ascii 1.0'] + xyz + ['element face 1',
                                                             'property list uchar int vertex_indices'],
                               b'0 0 0\n1 0 0\n0 1 0\n0\n'), 13, 'a face needs at least one vertex')
# Found by fuzzing: a binary list length read from the data made CGAL's
# reader allocate gigabytes.
case('ply_binary_list_too_long.ply', ply(['format binary_little_endian 1.0'] + xyz + ['element face 1',
                                                                                   'property list uint int vertex_indices'],
                                         struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack('<I', 4000000000)
                                         + struct.pack('<3i', 0, 1, 2)), 0,
     "a 'face' row's list 'vertex_indices' announces 4000000000 entries, more than the 12 bytes left can hold")
case('ply_binary_truncated.ply', ply(['format binary_little_endian 1.0'] + xyz, struct.pack('<7f', 0, 0, 0, 1, 0, 0, 0)), 0,
     'the header announces 3 vertices, more than the 28 bytes after the header can hold')
# Found by fuzzing: '#' is no comment in PLY, and CGAL's reader, reading on
# past 'end_header#', took binary data for header lines.
case('ply_end_header_suffix.ply', b'ply\nformat binary_little_endian 1.0\n' + '\n'.join(xyz).encode() +
     b'\nend_header#\n' + struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0), 7,
     "unexpected header line starting with 'end_header#'")
# Found by fuzzing: CGAL's reader asserts (or, without assertions,
# dereferences a null pointer) when a property it reads has another type.
case('ply_integer_coordinates.ply', ply(['format ascii 1.0', 'element vertex 3', 'property int x', 'property float y',
                                         'property float z'], b'0 0 0\n1 0 0\n0 1 0\n'), 0,
     "the 'vertex' property 'x' is of type 'int': CGAL's PLY reader needs a float or a double")
case('ply_vertices_list_coordinate.ply', ply(['format ascii 1.0', 'element vertices 1', 'property float x',
                                              'property list uchar float y', 'property float z'], b'0 1 0 0\n'), 0,
     "the 'vertices' property 'y' is a list: CGAL's PLY reader needs a float or a double")
case('ply_color_types.ply', ply(['format ascii 1.0'] + xyz + ['property uchar red', 'property float green',
                                                               'property uchar g', 'property uchar blue'],
                                 b'0 0 0 1 0.5 1 1\n1 0 0 1 0.5 1 1\n0 1 0 1 0.5 1 1\n'), 0,
     "the 'vertex' property 'green' is of type 'float': CGAL's PLY reader needs a uchar")
case('ply_face_index_type.ply', ply(['format ascii 1.0'] + xyz + ['element face 1', 'property list uchar float vertex_indices'],
                                    b'0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n'), 0,
     "the 'face' element has no list 'vertex_indices' of int or uint: CGAL's PLY reader needs one")
case('ply_non_numeric_ascii.ply', ply(['format ascii 1.0'] + xyz, b'0 0 0\n1 zero 0\n0 1 0\n'), 9,
     "expected a number, found 'zero'")
case('ply_nan_binary.ply', ply(['format binary_little_endian 1.0'] + xyz,
                               struct.pack('<9f', 0, 0, 0, 1, float('nan'), 0, 0, 1, 0)), 0,
     'vertex 1 has a coordinate that is not finite')
case('ply_face_out_of_range.ply', ply(['format ascii 1.0'] + xyz + ['element face 1',
                                                                      'property list uchar int vertex_indices'],
                                      b'0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n'), 0,
     'a face uses vertex index 9, out of range: the file has 3 vertices')

# The plain dD complex format
case('sc_bad_header.sc', 'SIMPLICIAL_COMPLEX 1\n', 1, "expected the header 'SIMPLICIAL_COMPLEX_D 1'")
case('sc_vertex_out_of_range.sc',
     'SIMPLICIAL_COMPLEX_D 1\ndimension 2\npoints 3\n0 0\n1 0\n0 1\nmaximal_simplices 1\n0 1 5\n', 8,
     'vertex id 5 is out of range: the file has 3 points')
case('sc_truncated.sc',
     'SIMPLICIAL_COMPLEX_D 1\ndimension 2\npoints 3\n0 0\n1 0\n0 1\nmaximal_simplices 2\n0 1 2\n', 8,
     'the file announces 2 simplices, it ends after 1')
case('sc_missing_keyword.sc', 'SIMPLICIAL_COMPLEX_D 1\ndim 2\n', 2, "expected 'dimension D'")

with open('expected_errors.txt', 'w') as f:
    f.write('# file|line|message: what each reader must say about each file here (line 0: the whole file)\n')
    for name, line, message in cases:
        f.write('%s|%d|%s\n' % (name, line, message))
