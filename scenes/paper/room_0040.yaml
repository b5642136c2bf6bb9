format: pipetool/scene-1
name: room_0040
cell: 0.1
room: [5.0, 6.9, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.7]
- kind: column
  min: [0.0, 6.4, 0.0]
  max: [0.5, 6.9, 3.7]
- kind: column
  min: [4.5, 0.0, 0.0]
  max: [5.0, 0.5, 3.7]
- kind: column
  min: [4.5, 6.4, 0.0]
  max: [5.0, 6.9, 3.7]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [5.0, 0.3, 3.7]
  role: main
- kind: beam
  min: [0.0, 6.6, 3.0]
  max: [5.0, 6.9, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 6.9, 3.7]
  role: main
- kind: beam
  min: [4.7, 0.0, 3.0]
  max: [5.0, 6.9, 3.7]
  role: main
- kind: beam
  min: [0.0, 2.0, 3.4]
  max: [5.0, 2.2, 3.7]
  role: secondary
- kind: beam
  min: [0.0, 4.9, 3.4]
  max: [5.0, 5.1, 3.7]
  role: secondary
pipes:
- id: p1
  start: [5.0, 5.95, 2.05]
  end: [0.0, 6.05, 2.75]
  diameter: 0.1
