format: pipetool/scene-1
name: room_0088
cell: 0.1
room: [7.5, 8.1, 3.2]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.2]
- kind: column
  min: [0.0, 7.5, 0.0]
  max: [0.6, 8.1, 3.2]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.6, 4.2, 3.2]
- kind: column
  min: [6.9, 0.0, 0.0]
  max: [7.5, 0.6, 3.2]
- kind: column
  min: [6.9, 7.5, 0.0]
  max: [7.5, 8.1, 3.2]
- kind: column
  min: [6.9, 3.6, 0.0]
  max: [7.5, 4.2, 3.2]
- kind: column
  min: [3.7, 0.0, 0.0]
  max: [4.3, 0.6, 3.2]
- kind: column
  min: [3.7, 7.5, 0.0]
  max: [4.3, 8.1, 3.2]
- kind: column
  min: [3.7, 3.6, 0.0]
  max: [4.3, 4.2, 3.2]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [7.5, 0.3, 3.2]
  role: main
- kind: beam
  min: [0.0, 7.8, 2.5]
  max: [7.5, 8.1, 3.2]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.3, 8.1, 3.2]
  role: main
- kind: beam
  min: [7.2, 0.0, 2.5]
  max: [7.5, 8.1, 3.2]
  role: main
- kind: beam
  min: [3.9, 0.0, 2.5]
  max: [4.2, 8.1, 3.2]
  role: main
- kind: beam
  min: [0.0, 3.8, 2.5]
  max: [7.5, 4.1, 3.2]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.8]
  max: [7.5, 3.7, 3.2]
  role: secondary
- kind: beam
  min: [0.0, 6.6, 2.8]
  max: [7.5, 6.8, 3.2]
  role: secondary
pipes:
- id: p1
  start: [7.5, 0.85, 0.75]
  end: [0.0, 2.65, 1.85]
  diameter: 0.1
