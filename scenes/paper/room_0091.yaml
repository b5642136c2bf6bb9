format: pipetool/scene-1
name: room_0091
cell: 0.1
room: [8.1, 9.9, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 2.8]
- kind: column
  min: [0.0, 9.2, 0.0]
  max: [0.7, 9.9, 2.8]
- kind: column
  min: [0.0, 4.6, 0.0]
  max: [0.7, 5.3, 2.8]
- kind: column
  min: [7.4, 0.0, 0.0]
  max: [8.1, 0.7, 2.8]
- kind: column
  min: [7.4, 9.2, 0.0]
  max: [8.1, 9.9, 2.8]
- kind: column
  min: [7.4, 4.6, 0.0]
  max: [8.1, 5.3, 2.8]
- kind: column
  min: [3.4, 0.0, 0.0]
  max: [4.1, 0.7, 2.8]
- kind: column
  min: [3.4, 9.2, 0.0]
  max: [4.1, 9.9, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [8.1, 0.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 9.6, 2.1]
  max: [8.1, 9.9, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [0.3, 9.9, 2.8]
  role: main
- kind: beam
  min: [7.8, 0.0, 2.1]
  max: [8.1, 9.9, 2.8]
  role: main
- kind: beam
  min: [3.6, 0.0, 2.1]
  max: [3.9, 9.9, 2.8]
  role: main
- kind: beam
  min: [0.0, 4.8, 2.1]
  max: [8.1, 5.1, 2.8]
  role: main
- kind: beam
  min: [0.0, 3.3, 2.5]
  max: [8.1, 3.5, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 6.3, 2.5]
  max: [8.1, 6.5, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 8.4, 2.5]
  max: [8.1, 8.6, 2.8]
  role: secondary
pipes:
- id: p1
  start: [8.1, 0.95, 0.55]
  end: [0.0, 4.25, 0.95]
  diameter: 0.1
