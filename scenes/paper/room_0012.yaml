format: pipetool/scene-1
name: room_0012
cell: 0.1
room: [9.2, 8.3, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.3]
- kind: column
  min: [0.0, 7.9, 0.0]
  max: [0.4, 8.3, 3.3]
- kind: column
  min: [0.0, 3.5, 0.0]
  max: [0.4, 3.9, 3.3]
- kind: column
  min: [8.8, 0.0, 0.0]
  max: [9.2, 0.4, 3.3]
- kind: column
  min: [8.8, 7.9, 0.0]
  max: [9.2, 8.3, 3.3]
- kind: column
  min: [8.8, 3.5, 0.0]
  max: [9.2, 3.9, 3.3]
- kind: column
  min: [4.7, 0.0, 0.0]
  max: [5.1, 0.4, 3.3]
- kind: column
  min: [4.7, 7.9, 0.0]
  max: [5.1, 8.3, 3.3]
- kind: column
  min: [4.7, 3.5, 0.0]
  max: [5.1, 3.9, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [9.2, 0.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 7.9, 2.5]
  max: [9.2, 8.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.4, 8.3, 3.3]
  role: main
- kind: beam
  min: [8.8, 0.0, 2.5]
  max: [9.2, 8.3, 3.3]
  role: main
- kind: beam
  min: [4.7, 0.0, 2.5]
  max: [5.1, 8.3, 3.3]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.5]
  max: [9.2, 3.9, 3.3]
  role: main
- kind: beam
  min: [0.0, 2.4, 2.7]
  max: [9.2, 2.7, 3.3]
  role: secondary
- kind: beam
  min: [0.0, 5.8, 2.7]
  max: [9.2, 6.1, 3.3]
  role: secondary
pipes:
- id: p1
  start: [0.0, 6.05, 0.55]
  end: [5.95, 8.3, 1.25]
  diameter: 0.1
